format: mlps_hps/2
algorithm: hps
state: [hand, mug, subtask, subtasks_done, decisions]
state_dim: 13
skills:
  - {name: push, kind: parameterized, z_dim: 4, z_lower: [0.31659483686089518, -2.0423981845378876, -0.216539354249835, 1.0137242063879968], z_upper: [5.1709185361862176, 3.5515348017215729, 6.4450615048408491, 6.7633632421493513], duration: 500}
  - {name: button, kind: parameterized, z_dim: 4, z_lower: [-4.8054536938667294, -1.847785660624504, -0.17710693366825581, 0.53995351716876028], z_upper: [-3.795025420188904, 3.0740724623203275, 3.6965463161468493, 1.8453328251838683], duration: 500}
  - {name: return, kind: discrete, z_dim: 0, z_lower: [], z_upper: [], duration: 500}
  - {name: reach, kind: discrete, z_dim: 0, z_lower: [], z_upper: [], duration: 500}
  - {name: pull, kind: parameterized, z_dim: 2, z_lower: [-1, -1], z_upper: [1, 1], duration: 500}
agent:
  algorithm: hps
  state_mean: [0.0, 0.6, 0.15, 0.0, 0.65, 0.035, 0.2, 0.2, 0.2, 0.2, 0.2, 2.5, 2.5]
  state_std: [0.1, 0.15, 0.1, 0.1, 0.1, 0.02, 0.4, 0.4, 0.4, 0.4, 0.4, 2.5, 2.5]
  discrete_update: expected
  discrete_entropy: 1.0
weights: {file: weights.pt, sha256: 7545d6f46430ae9611a7afab154c3d3954650bdd9d6c324a2998522c69ed4dfa}
provenance:
  blas_core: Haswell
