robot: point
family: gather
robot_config:
  reset_noise: 0.1
family_config:
  horizon: 400
  coin_range: [-4.5, 4.5]
  midlane: 8.0
  length: 16.0
  coin1_y: 5.0
  coin2_y: 11.0
  coin_radius: 1.0
  coin_bonus: 10.0
  goal_bonus: 20.0
mlps:
  train_tasks: 64
  alpha: 10
  beta: 0.1
  kappa: 0.5
  meta_batch: 8
  embedding_batch: 64
  encoder_hidden: [64, 64, 64]
  hidden: [64, 64]
  lr: 3.0e-4
  context_next_obs: true
  reward_scale: 20
  kl_weight: 0.1
  latent_dim: 2
  encoder_dims: [x, y]
  policy_dims: [x, y, proprio, coins]
  batch_size: 128
  iterations: 300
  initial_steps: 300
  tasks_per_iteration: 4
  steps_prior: 150
  steps_extra_posterior: 150
  train_steps: 300
  replay_capacity: 20000
  meta_test: {tasks: 10, every: 10}
  bounds: {repeats: 2}
