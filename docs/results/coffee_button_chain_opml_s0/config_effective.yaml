robot: gripper
family: coffee_button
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
