robot: gripper
family: coffee_pull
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
mlps:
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
