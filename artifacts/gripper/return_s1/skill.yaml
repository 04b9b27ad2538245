format_version: 2
name: return
robot: gripper
family: return
kind: discrete
z_dim: 0
action_dim: 4
duration: 500
bounds:
  lower:
    []
  upper:
    []
observation:
  - name: hand
    size: 3
  - name: grip
    size: 1
  - name: mug
    size: 3
  - name: mug_quat
    size: 4
policy_inputs:
  - hand
  - grip
  - mug
  - mug_quat
encoder_inputs:
  []
hyperparameters:
  latent_dim: 0
  train_tasks: 1
  meta_batch: 1
  tasks_per_iteration: 1
  encoder_dims: []
  hidden: [128, 128]
  lr: 3.0e-4
  batch_size: 256
  obs_std_floor: 0.02
  iterations: 100
  initial_steps: 1000
  steps_prior: 1000
  train_steps: 1000
  replay_capacity: 50000
  meta_test: {tasks: 10, every: 10}
  seed: 1
  env:
    robot_config:
      action_scale: 0.01
      workspace_low: [-0.5, 0.35, 0.02]
      workspace_high: [0.5, 1.0, 0.5]
      reset_noise: 0.0
    family_config:
      horizon: 500
      end_on_success: false
      machine: [0.0, 0.945]
      mug_x_range: [-0.1, 0.1]
      mug_y_range: [0.55, 0.75]
      hand_x_range: [-0.1, 0.1]
      hand_y_range: [0.45, 0.65]
      hand_z_range: [0.12, 0.3]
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
  git_commit: 9e40cc04266e8ff825de2424323f6bfd3346e4f1
  seed: 1
  steps: 201000
  metrics:
    bounds_success: 1
    heldout_return: 4869.35
    heldout_seed: 2
    heldout_success: 1.0
    heldout_success_at_end: 0.03
    heldout_tasks: 100
    iteration: 100
    meta_test_return: 4896.0477111242562
    meta_test_success: 1
    train_steps: 100000
    wall_seconds: 1542.8727930000007
  blas_core: Haswell
weights:
  file: weights.bin
  sha256: 326405a2c621d0d010688de318ee0651cb710b6720dfbf8a5d72365f67bef56c
  tensors:
    actor.log_std.bias: [4]
    actor.log_std.weight: [4, 128]
    actor.mean.bias: [4]
    actor.mean.weight: [4, 128]
    actor.obs_mean: [11]
    actor.obs_std: [11]
    actor.trunk.0.bias: [128]
    actor.trunk.0.weight: [128, 11]
    actor.trunk.1.bias: [128]
    actor.trunk.1.weight: [128, 128]
