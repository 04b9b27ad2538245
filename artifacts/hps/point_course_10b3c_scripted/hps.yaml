format: mlps_hps/2
algorithm: hps
state: [x, y_course, barriers]
state_dim: 3
skills:
  - {name: doorway, kind: parameterized, z_dim: 1, z_lower: [-1], z_upper: [1], duration: 150}
  - {name: bridge, kind: parameterized, z_dim: 1, z_lower: [-1], z_upper: [1], duration: 150}
  - {name: gather, kind: parameterized, z_dim: 2, z_lower: [-1, -1], z_upper: [1, 1], duration: 200}
  - {name: box, kind: discrete, z_dim: 0, z_lower: [], z_upper: [], duration: 250}
agent:
  algorithm: hps
  state_mean: [0.0, 100.0, 5.0]
  state_std: [5.0, 100.0, 5.0]
  discrete_update: expected
  discrete_entropy: 1.0
weights: {file: weights.pt, sha256: debd14ecc04d6e26e6681a3b2d7461e11628f702d719c7733ff7c2d89c6d4851}
