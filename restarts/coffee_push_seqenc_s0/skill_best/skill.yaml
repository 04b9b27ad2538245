format_version: 2
name: push
robot: gripper
family: coffee_push
kind: parameterized
z_dim: 4
action_dim: 4
duration: 500
bounds:
  lower:
    - 2.3796246767044069
    - 1.4286557480692865
    - -5.6435613036155701
    - 3.5430082917213439
  upper:
    - 4.3214099287986745
    - 3.8714898288249966
    - -2.3183226048946382
    - 5.6059618592262259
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
  demonstrations:
    episodes: 4
    action_noise: 0.05
    task_params: [0, 1]
    controller: {name: coffee_push_demo, kind: scripted, controller: coffee_push, center: [0, 0], half_range: [1, 1], carry_lift: 0.03}
    bc_weight: 0.4
    q_filter: false
  encoder: sequential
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
      goal_x_range: [-0.1, 0.1]
      goal_y_range: [0.70, 0.79]
      mug_x_range: [-0.17, 0.17]
      mug_y_range: [0.50, 0.71]
      min_separation: 0.15
      observe_goal: false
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
  git_commit: 076a146e1066b1e59b6e725904be3844a67a83da
  seed: 0
  steps: 42342
  metrics:
    bounds_success: 0.75
    iteration: 10
    meta_test_return: 1282.3550559453747
    meta_test_success: 0.69999999999999996
    meta_test_tasks: 10
    train_steps: 10000
    wall_seconds: 293.78774486800091
  blas_core: Haswell
weights:
  file: weights.bin
  sha256: b88f9ab081f7e1829613e0996fa0ac3e622c2e51b5acb82e4312e1237267b547
  tensors:
    actor.log_std.bias: [4]
    actor.log_std.weight: [4, 128]
    actor.mean.bias: [4]
    actor.mean.weight: [4, 128]
    actor.obs_mean: [11]
    actor.obs_std: [11]
    actor.trunk.0.bias: [128]
    actor.trunk.0.weight: [128, 15]
    actor.trunk.1.bias: [128]
    actor.trunk.1.weight: [128, 128]
    encoder.attention.bias: [1]
    encoder.attention.weight: [1, 64]
    encoder.convs.0.bias: [64]
    encoder.convs.0.weight: [64, 64, 2]
    encoder.convs.1.bias: [64]
    encoder.convs.1.weight: [64, 64, 2]
    encoder.convs.2.bias: [64]
    encoder.convs.2.weight: [64, 64, 2]
    encoder.convs.3.bias: [64]
    encoder.convs.3.weight: [64, 64, 2]
    encoder.head.bias: [8]
    encoder.head.weight: [8, 64]
    encoder.in_mean: [8]
    encoder.in_std: [8]
    encoder.input.bias: [64]
    encoder.input.weight: [64, 8]
