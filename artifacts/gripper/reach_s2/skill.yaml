format_version: 2
name: reach
robot: gripper
family: reach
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
  demonstrations:
    episodes: 8
    action_noise: 0.05
    task_params: []
    bc_weight: 0.4
    q_filter: false
    controller: {name: reach_demo, kind: scripted, controller: coffee_reach}
  seed: 2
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
  git_commit: b261f9085e34bb407da2cc516c11620b7a519e06
  seed: 2
  steps: 193092
  metrics:
    bounds_success: 0.66666666666666663
    heldout_return: 4197.04
    heldout_seed: 2
    heldout_success: 0.92
    heldout_success_at_end: 0.68
    heldout_tasks: 100
    iteration: 100
    meta_test_return: 4238.8910659470366
    meta_test_success: 1
    train_steps: 100000
    wall_seconds: 808.99993999999981
  blas_core: Haswell
weights:
  file: weights.bin
  sha256: 40e9d654cd9cfe0a12d6e661169ff443887de68290623ec81448ff0a080ab200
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
