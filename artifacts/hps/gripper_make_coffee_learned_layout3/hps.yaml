format: mlps_hps/2
algorithm: hps
state: [hand, mug, subtask, subtasks_done, decisions]
state_dim: 13
skills:
  - {name: push, kind: parameterized, z_dim: 4, z_lower: [0.31659483686089518, -2.0423981845378876, -0.216539354249835, 1.0137242063879968], z_upper: [5.1709185361862176, 3.5515348017215729, 6.4450615048408491, 6.7633632421493513], duration: 500}
  - {name: button, kind: parameterized, z_dim: 4, z_lower: [-3.4984324276447296, -3.1554657161235808, -4.6693044662475582, -0.24542274326086033], z_upper: [-1.3023270756006242, -0.0051595353521413975, 5.0190034985542287, 3.5060114502906798], duration: 500}
  - {name: return, kind: discrete, z_dim: 0, z_lower: [], z_upper: [], duration: 500}
  - {name: reach, kind: discrete, z_dim: 0, z_lower: [], z_upper: [], duration: 500}
  - {name: pull, kind: parameterized, z_dim: 2, z_lower: [-1, -1], z_upper: [1, 1], duration: 500}
agent:
  algorithm: hps
  state_mean: [0.0, 0.6, 0.15, 0.0, 0.65, 0.035, 0.2, 0.2, 0.2, 0.2, 0.2, 2.5, 2.5]
  state_std: [0.1, 0.15, 0.1, 0.1, 0.1, 0.02, 0.4, 0.4, 0.4, 0.4, 0.4, 2.5, 2.5]
  discrete_update: expected
  discrete_entropy: 1.0
weights: {file: weights.pt, sha256: 0cdce1f55edf8c077fc0aa3ce5c53b3e8affa3e7e651745943fc684786a786df}
provenance:
  blas_core: Haswell
