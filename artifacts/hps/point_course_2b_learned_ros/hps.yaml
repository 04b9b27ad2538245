format: mlps_hps/2
algorithm: hps
state: [x, y_course, barriers]
state_dim: 3
skills:
  - {name: goal, kind: parameterized, z_dim: 2, z_lower: [-2.5649198949337007, -1.6785823553800583], z_upper: [0.59799718707799843, 1.7486243098974228], duration: 200}
  - {name: bridge, kind: parameterized, z_dim: 2, z_lower: [-1.962360355257988, -1.2569359868764878], z_upper: [-1.8293478995561601, 0.83628644645214045], duration: 150}
  - {name: gather, kind: parameterized, z_dim: 2, z_lower: [-4.2234867811203003, -0.1886563718318939], z_upper: [1.5465714186429975, 2.6201072752475723], duration: 250}
  - {name: box, kind: discrete, z_dim: 0, z_lower: [], z_upper: [], duration: 300}
agent:
  algorithm: hps
  state_mean: [0.0, 25.0, 1.0]
  state_std: [5.0, 25.0, 1.0]
  discrete_update: expected
  discrete_entropy: 1.0
weights: {file: weights.pt, sha256: 918a2cf27605e2b71e0ec32c4cc9035f9749e305536d6ac915d05c867bb286ca}
provenance:
  blas_core: Haswell
