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
    - -2.1833166539669038
    - 2.7579879283905031
    - 0.064502370730042474
    - -1.6695027202367783
  upper:
    - 2.627601486444473
    - 6.3037372350692733
    - 3.8774471342563617
    - 3.8021028935909262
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
  beta: 0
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
      max_mug_tilt_deg: 45.0
provenance:
  git_commit: 022ded449440ce78a325e9330db0d314c537a115
  seed: 0
  steps: 624615
  metrics:
    bounds_success: 0.80000000000000004
    heldout_return: 2566.02
    heldout_seed: 2
    heldout_success: 0.79
    heldout_success_at_end: 0.2
    heldout_tasks: 100
    iteration: 300
    meta_test_return: 2640.4453541333955
    meta_test_success: 0.69999999999999996
    train_steps: 300000
    wall_seconds: 5300.6636000000026
  blas_core: Haswell
weights:
  file: weights.bin
  sha256: 2de2632731e7d97615b4d94e44997c07ec0f015641fdb2f1de347b8790434039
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
