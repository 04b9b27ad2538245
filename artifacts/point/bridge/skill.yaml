format_version: 2
name: bridge
robot: point
family: bridge
kind: parameterized
z_dim: 2
action_dim: 2
duration: 300
bounds:
  lower:
    - -1.962360355257988
    - -1.2569359868764878
  upper:
    - -1.8293478995561601
    - 0.83628644645214045
observation:
  - name: x
    size: 1
  - name: y
    size: 1
  - name: proprio
    size: 4
  - name: coins
    size: 1
  - name: y_course
    size: 1
  - name: barriers
    size: 1
policy_inputs:
  - x
  - y
  - proprio
  - coins
encoder_inputs:
  - x
  - y
  - proprio
hyperparameters:
  train_tasks: 16
  alpha: 100
  beta: 1
  kappa: 0.1
  meta_batch: 8
  embedding_batch: 64
  encoder_hidden: [64, 64, 64]
  hidden: [64, 64]
  lr: 3.0e-4
  reward_scale: 20
  kl_weight: 0.1
  latent_dim: 2
  encoder_dims: [x, y, proprio]
  policy_dims: [x, y, proprio, coins]
  batch_size: 128
  iterations: 300
  initial_steps: 300
  tasks_per_iteration: 2
  steps_prior: 150
  steps_extra_posterior: 150
  train_steps: 300
  replay_capacity: 20000
  meta_test: {tasks: 10, every: 10}
  bounds: {repeats: 2}
  env:
    robot_config:
      reset_noise: 0.1
    family_config:
      horizon: 300
      wind_range: [-3.0, 3.0]
      midlane: 10.0
      length: 26.0
      chasm_length: 8.0
      bridge_width: 3.0
      bridge_x: 0.0
      drift_scale: 0.5
      goal_bonus: 20.0
provenance:
  git_commit: 4ab2134cc5a846feb4be99c8edbe452ce8e4e771
  seed: 0
  steps: 298188
  metrics:
    bounds_success: 1
    meta_test_return: 45.199441283990659
    meta_test_success: 1
    train_steps: 90000
weights:
  file: weights.bin
  sha256: 05c4e4b4ed47b29fb0fb20b49f38e3d1db7e94a0b0e8adbd1adbc467c374163c
  tensors:
    actor.log_std.bias: [2]
    actor.log_std.weight: [2, 64]
    actor.mean.bias: [2]
    actor.mean.weight: [2, 64]
    actor.obs_mean: [7]
    actor.obs_std: [7]
    actor.trunk.0.bias: [64]
    actor.trunk.0.weight: [64, 9]
    actor.trunk.1.bias: [64]
    actor.trunk.1.weight: [64, 64]
    encoder.in_mean: [9]
    encoder.in_std: [9]
    encoder.net.layers.0.bias: [64]
    encoder.net.layers.0.weight: [64, 9]
    encoder.net.layers.1.bias: [64]
    encoder.net.layers.1.weight: [64, 64]
    encoder.net.layers.2.bias: [64]
    encoder.net.layers.2.weight: [64, 64]
    encoder.net.layers.3.bias: [4]
    encoder.net.layers.3.weight: [4, 64]
