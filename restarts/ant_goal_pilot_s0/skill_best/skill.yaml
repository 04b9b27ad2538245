format_version: 2
name: goal
robot: ant
family: goal
kind: parameterized
z_dim: 2
action_dim: 8
duration: 400
bounds:
  lower:
    - -1.0396446913480759
    - -1.3658582746982575
  upper:
    - 0.75262794196605731
    - 0.62850379049778005
observation:
  - name: x
    size: 1
  - name: y
    size: 1
  - name: proprio
    size: 27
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
  train_tasks: 100
  alpha: 10
  beta: 1
  kappa: 0.5
  meta_batch: 8
  embedding_batch: 100
  encoder_hidden: [400, 400, 400]
  hidden: [300, 300]
  lr: 3.0e-4
  kl_weight: 0.1
  latent_dim: 2
  encoder_dims: [x, y]
  policy_dims: [x, y, proprio, coins]
  context_next_obs: false
  context_obs_delta: true
  context_step_scale: own
  context_clip: 5
  reward_scale: 100
  batch_size: 128
  iterations: 300
  initial_steps: 400
  tasks_per_iteration: 2
  steps_prior: 400
  steps_extra_posterior: 400
  train_steps: 1000
  replay_capacity: 20000
  checkpoint_every: 5
  meta_test: {tasks: 10, context_episodes: 2, every: 10, deterministic: true}
  bounds: {repeats: 2}
  seed: 0
  env:
    robot_config:
      reset_noise_qpos: 0.1
      reset_noise_qvel: 0.1
      healthy_z_min: 0.2
      healthy_z_max: 1.0
      frame_skip: 5
      floor_plane: true
      merge_static_boxes: true
    family_config:
      horizon: 400
      door_range: [-10.0, 10.0]
      midlane: 10.0
      length: 25.0
      door_width: 3.0
      door_bonus: 10.0
      goal_bonus: 20.0
provenance:
  git_commit: 4ecbb4e9300957ca5a4ae54c2ff794d5ad12897e
  seed: 0
  steps: 163142
  metrics:
    bounds_success: 0
    iteration: 60
    meta_test_return: 2.7609167319095009
    meta_test_success: 0
    meta_test_tasks: 10
    train_steps: 60000
    wall_seconds: 20101.354874051995
  blas_core: Haswell
weights:
  file: weights.bin
  sha256: 159a1e7cc2feba2a934d1ee9f7ee8f5c290144df7d6527eb0572a3aada2d0078
  tensors:
    actor.log_std.bias: [8]
    actor.log_std.weight: [8, 300]
    actor.mean.bias: [8]
    actor.mean.weight: [8, 300]
    actor.obs_mean: [30]
    actor.obs_std: [30]
    actor.trunk.0.bias: [300]
    actor.trunk.0.weight: [300, 32]
    actor.trunk.1.bias: [300]
    actor.trunk.1.weight: [300, 300]
    encoder.in_mean: [13]
    encoder.in_std: [13]
    encoder.net.layers.0.bias: [400]
    encoder.net.layers.0.weight: [400, 13]
    encoder.net.layers.1.bias: [400]
    encoder.net.layers.1.weight: [400, 400]
    encoder.net.layers.2.bias: [400]
    encoder.net.layers.2.weight: [400, 400]
    encoder.net.layers.3.bias: [4]
    encoder.net.layers.3.weight: [4, 400]
