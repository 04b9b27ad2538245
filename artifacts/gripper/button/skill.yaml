format_version: 2
name: button
robot: gripper
family: coffee_button
kind: parameterized
z_dim: 4
action_dim: 4
duration: 500
bounds:
  lower:
    - -4.8054536938667294
    - -1.847785660624504
    - -0.17710693366825581
    - 0.53995351716876028
  upper:
    - -3.795025420188904
    - 3.0740724623203275
    - 3.6965463161468493
    - 1.8453328251838683
observation:
  - name: hand
    size: 3
  - name: grip
    size: 1
  - name: mug
    size: 3
  - name: mug_quat
    size: 4
  - name: button
    size: 3
policy_inputs:
  - hand
  - grip
  - mug
  - mug_quat
  - button
encoder_inputs:
  - hand
hyperparameters:
  train_tasks: 20
  alpha: 0
  beta: 0.1
  kappa: 0.5
  meta_batch: 8
  embedding_batch: 64
  encoder_hidden: [128, 128, 128]
  hidden: [128, 128]
  lr: 3.0e-4
  kl_weight: 0.1
  latent_dim: 4
  encoder_dims: [hand]
  dtw_dims: [hand]
  batch_size: 128
  iterations: 300
  initial_steps: 1000
  tasks_per_iteration: 2
  steps_prior: 500
  steps_extra_posterior: 500
  train_steps: 1000
  replay_capacity: 50000
  meta_test: {tasks: 10, every: 10}
  bounds: {repeats: 2}
  obs_std_floor: 0.02
  seed: 0
  env:
    robot_config:
      action_scale: 0.01
      workspace_low: [-0.5, 0.35, 0.02]
      workspace_high: [0.5, 1.0, 0.5]
      reset_noise: 0.0
    family_config:
      horizon: 500
      end_on_success: false
      button_x_range: [-0.1, 0.1]
      button_y_range: [0.58, 0.76]
      scene:
        mug_radius: 0.03
        mug_half_height: 0.035
        mug_mass: 0.25
        friction: 0.5
        button_travel: 0.03
        button_stiffness: 50.0
        button_damping: 2.0
        press_threshold: 0.02
        hand_home: [0.0, 0.4, 0.2]
        above_mug: 0.12
        mug_success: 0.07
        hand_success: 0.05
provenance:
  git_commit: 6936d6fc2cdb4d3b1f90faf3710c93a72c82bf24
  seed: 0
  steps: 620000
  metrics:
    bounds_success: 0.125
    heldout_return: 3051.52
    heldout_seed: 2
    heldout_success: 1.0
    heldout_success_at_end: 0.24
    heldout_tasks: 100
    iteration: 300
    meta_test_return: 2540.1669008072722
    meta_test_success: 0.10000000000000001
    train_steps: 300000
    wall_seconds: 13071.671089999998
  blas_core: Haswell
weights:
  file: weights.bin
  sha256: 8aa7d90dce50079de9ea5414e15adb20815a02b425779d4ff802156cde3b461d
  tensors:
    actor.log_std.bias: [4]
    actor.log_std.weight: [4, 128]
    actor.mean.bias: [4]
    actor.mean.weight: [4, 128]
    actor.obs_mean: [14]
    actor.obs_std: [14]
    actor.trunk.0.bias: [128]
    actor.trunk.0.weight: [128, 18]
    actor.trunk.1.bias: [128]
    actor.trunk.1.weight: [128, 128]
    encoder.in_mean: [8]
    encoder.in_std: [8]
    encoder.net.layers.0.bias: [128]
    encoder.net.layers.0.weight: [128, 8]
    encoder.net.layers.1.bias: [128]
    encoder.net.layers.1.weight: [128, 128]
    encoder.net.layers.2.bias: [128]
    encoder.net.layers.2.weight: [128, 128]
    encoder.net.layers.3.bias: [8]
    encoder.net.layers.3.weight: [8, 128]
