format_version: 2
name: goal
robot: point
family: goal
kind: parameterized
z_dim: 2
action_dim: 2
duration: 400
bounds:
  lower:
    - -2.2622333407402038
    - -1.3644858628511429
  upper:
    - 2.7625225305557231
    - 1.0426628038287153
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
hyperparameters:
  train_tasks: 16
  alpha: 10
  beta: 1
  kappa: 0.5
  meta_batch: 8
  embedding_batch: 64
  encoder_hidden: [64, 64, 64]
  hidden: [64, 64]
  lr: 3.0e-4
  kl_weight: 0.1
  latent_dim: 2
  encoder_dims: [x, y]
  policy_dims: [x, y, proprio, coins]
  encoder: product
  context_next_obs: false
  context_obs_delta: true
  context_step_scale: own
  context_clip: 5
  obs_std_floor: 1.0
  seq_channels: 64
  seq_layers: 4
  seq_length: 64
  dtw_dims: [x, y]
  dtw_length: 50
  dtw_normalization: mean
  encoder_tau: 0.005
  discount: 0.99
  tau: 0.005
  reward_scale: 20
  policy_mean_reg: 1.0e-3
  policy_std_reg: 1.0e-3
  batch_size: 128
  iterations: 300
  initial_steps: 300
  tasks_per_iteration: 2
  steps_prior: 150
  steps_posterior: 0
  steps_extra_posterior: 150
  train_steps: 300
  replay_capacity: 20000
  checkpoint_every: 10
  threads: 1
  seed: 1
  meta_test:
    tasks: 10
    context_episodes: 2
    every: 10
    deterministic: true
  bounds:
    percent: 95
    repeats: 2
  demonstrations:
    episodes: 0
    action_noise: 0.2
    task_params: []
  env:
    robot_config:
      reset_noise: 0.1
    family_config:
      horizon: 400
      door_range: [-10.0, 10.0]
      midlane: 10.0
      length: 25.0
      door_width: 3.0
      door_bonus: 10.0
      goal_bonus: 20.0
provenance:
  git_commit: 508ce02187dabbc6e9948ba22169956e2644584f
  seed: 1
  steps: 126342
  metrics:
    bounds_success: 0.625
    iteration: 80
    meta_test_return: 52.214849304731345
    meta_test_success: 0.90000000000000002
    meta_test_tasks: 10
    train_steps: 24000
    wall_seconds: 384.17152568100278
  blas_core: Haswell
weights:
  file: weights.bin
  sha256: da3b46ac132986a219db76c61ff3ea8722da96114d579ad33748e96341bd9a44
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
    encoder.in_mean: [7]
    encoder.in_std: [7]
    encoder.net.layers.0.bias: [64]
    encoder.net.layers.0.weight: [64, 7]
    encoder.net.layers.1.bias: [64]
    encoder.net.layers.1.weight: [64, 64]
    encoder.net.layers.2.bias: [64]
    encoder.net.layers.2.weight: [64, 64]
    encoder.net.layers.3.bias: [4]
    encoder.net.layers.3.weight: [4, 64]
