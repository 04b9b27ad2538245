robot: gripper
family: reach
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
mlps:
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
