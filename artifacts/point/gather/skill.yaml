format_version: 2
name: gather
robot: point
family: gather
kind: parameterized
z_dim: 2
action_dim: 2
duration: 400
bounds:
  lower:
    - -4.2234867811203003
    - -0.1886563718318939
  upper:
    - 1.5465714186429975
    - 2.6201072752475723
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
  beta: 0.1
  kappa: 0.5
  meta_batch: 8
  embedding_batch: 64
  encoder_hidden: [64, 64, 64]
  hidden: [64, 64]
  lr: 3.0e-4
  context_next_obs: true
  reward_scale: 20
  kl_weight: 0.1
  latent_dim: 2
  encoder_dims: [x, y]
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
      horizon: 400
      coin_range: [-4.5, 4.5]
      midlane: 8.0
      length: 16.0
      coin1_y: 5.0
      coin2_y: 11.0
      coin_radius: 1.0
      coin_bonus: 10.0
      goal_bonus: 20.0
provenance:
  git_commit: 4ab2134cc5a846feb4be99c8edbe452ce8e4e771
  seed: 0
  steps: 462355
  metrics:
    bounds_success: 0.09375
    meta_test_return: 20.419189314731028
    meta_test_success: 0.10000000000000001
    train_steps: 90000
weights:
  file: weights.bin
  sha256: fa167292bbf97b487f72d8813c700d731519d12a25ed87a2d3321742a4c0a06e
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
