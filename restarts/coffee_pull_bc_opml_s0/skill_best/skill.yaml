format_version: 2
name: pull
robot: gripper
family: coffee_pull
kind: parameterized
z_dim: 4
action_dim: 4
duration: 500
bounds:
  lower:
    - 1.5409433037042617
    - 1.7986461102962494
    - -5.5995756149291989
    - 0.9214044481515884
  upper:
    - 3.7693727910518646
    - 3.1165882050991058
    - -1.6309126555919649
    - 4.0058429360389702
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
  iterations: 100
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
    controller: {name: coffee_pull_demo, kind: scripted, controller: coffee_pull, center: [0, 0], half_range: [1, 1], carry_lift: 0.03}
    bc_weight: 0.4
    q_filter: false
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
      goal_y_range: [0.55, 0.65]
      spout_x_range: [-0.1, 0.1]
      spout_y_range: [0.70, 0.79]
      mug_noise: 0.05
      min_separation: 0.1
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
  git_commit: 97ec71ee74148b5e8c9a5df0e1e6bda50eb85dbc
  seed: 0
  steps: 109250
  metrics:
    bounds_success: 0.67500000000000004
    iteration: 40
    meta_test_return: 2339.8199128952338
    meta_test_success: 0.80000000000000004
    meta_test_tasks: 10
    train_steps: 40000
    wall_seconds: 1151.889731472
  blas_core: Haswell
weights:
  file: weights.bin
  sha256: 9f87b579d920bbc45e98a07c90aa40618e1cc09533cff49d3ac00026a97e6353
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
