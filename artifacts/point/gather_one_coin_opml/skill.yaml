format_version: 2
name: gather_one_coin
robot: point
family: gather_one_coin
kind: parameterized
z_dim: 2
action_dim: 2
duration: 400
bounds:
  lower:
    - -3.0501048982143404
    - 0.76610362678766253
  upper:
    - 1.2947111904621122
    - 1.3312161862850185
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
  beta: 0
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
  context_next_obs: false
  context_obs_delta: true
  context_step_scale: own
  context_clip: 5
  reward_scale: 20
  batch_size: 128
  iterations: 600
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
      horizon: 400
      coin_range: [-4.5, 4.5]
      coin2_x: 0.0
      midlane: 8.0
      length: 16.0
      coin1_y: 5.0
      coin2_y: 11.0
      coin_radius: 1.0
      coin_bonus: 10.0
      goal_bonus: 20.0
provenance:
  git_commit: 1a0d00ee87a2582a1f35d859b5128bb1970d409c
  seed: 0
  steps: 802361
  metrics:
    bounds_success: 1
    iteration: 600
    meta_test_return: 51.027878401936377
    meta_test_success: 0.90000000000000002
    train_steps: 180000
  blas_core: Haswell
weights:
  file: weights.bin
  sha256: 21c53e5871f15833b5fa06ebb735fa3e2a94a39f5f85961d71e7391bb6b3b871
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
