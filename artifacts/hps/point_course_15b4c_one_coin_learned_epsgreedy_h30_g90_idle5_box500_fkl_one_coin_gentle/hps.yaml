format: mlps_hps/2
algorithm: hps
state: [x, y_course, barriers]
state_dim: 3
skills:
  - {name: goal, kind: parameterized, z_dim: 2, z_lower: [-2.5649198949337007, -1.6785823553800583], z_upper: [0.59799718707799843, 1.7486243098974228], duration: 200}
  - {name: bridge, kind: parameterized, z_dim: 2, z_lower: [-1.962360355257988, -1.2569359868764878], z_upper: [-1.8293478995561601, 0.83628644645214045], duration: 150}
  - {name: gather, kind: parameterized, z_dim: 2, z_lower: [-2.0130268067121504, -0.52367352098226549], z_upper: [1.5542057782411576, 1.2575040578842163], duration: 250}
  - {name: box, kind: discrete, z_dim: 0, z_lower: [], z_upper: [], duration: 500}
agent:
  algorithm: hps
  state_mean: [0.0, 150.0, 7.5]
  state_std: [5.0, 150.0, 7.5]
  exploration: epsilon_greedy
  epsilon_start: 1.0
  epsilon_end: 0.1
  epsilon_decay_steps: 5000
  epsilon_random_z: true
  discrete_update: expected
  discrete_entropy: 1.0
  discrete_loss: forward_kl
  gamma: 0.9
weights: {file: weights.pt, sha256: 5fe9bba7c022152fef2afda00c8456007e1ed6980500e8b608020690642abb97}
provenance:
  blas_core: Haswell
