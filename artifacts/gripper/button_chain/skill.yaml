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
    - -3.4984324276447296
    - -3.1554657161235808
    - -4.6693044662475582
    - -0.24542274326086033
  upper:
    - -1.3023270756006242
    - -0.0051595353521413975
    - 5.0190034985542287
    - 3.5060114502906798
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
  obs_std_floor: 0.02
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
      hold_mug_fraction: 0.5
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
  git_commit: 2e8d23a4dbfc9ee60da1aa88e97af679465b02b2
  seed: 0
  steps: 320382
  metrics:
    bounds_success: 0.94999999999999996
    heldout_return: 2925.83
    heldout_seed: 2
    heldout_success: 0.98
    heldout_success_at_end: 0.24
    heldout_tasks: 100
    iteration: 140
    meta_test_return: 3322.7963877781681
    meta_test_success: 1
    meta_test_tasks: 10
    train_steps: 140000
    wall_seconds: 3383.0124078860008
  blas_core: Haswell
weights:
  file: weights.bin
  sha256: 5b51963b9e7e764a68d23782af407b5a0e49c922ab09f2784ee413b96b8c4772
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
