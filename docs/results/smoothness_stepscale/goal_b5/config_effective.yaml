robot: point
family: goal
robot_config:
  reset_noise: 0.1
family_config:
  horizon: 400
  door_range: [-10.0, 10.0]
  midlane: 10.0
  length: 25.0
  door_width: 3.0
  door_bonus: 10.0
  goal_bonus: 20.0
mlps:
  train_tasks: 16
  alpha: 10
  beta: 5
  kappa: 0.5
  meta_batch: 8
  embedding_batch: 64
  encoder_hidden: [64, 64, 64]
  hidden: [64, 64]
  lr: 3.0e-4
  kl_weight: 0.1
  latent_dim: 2
  encoder_dims: [x, y]
  policy_dims: [x, y, proprio, coins]
  encoder: product
  context_next_obs: false
  context_obs_delta: true
  context_step_scale: own
  context_clip: 5
  seq_channels: 64
  seq_layers: 4
  seq_length: 64
  dtw_dims: [x, y]
  dtw_length: 50
  dtw_normalization: mean
  encoder_tau: 0.005
  discount: 0.99
  tau: 0.005
  reward_scale: 20
  policy_mean_reg: 1.0e-3
  policy_std_reg: 1.0e-3
  batch_size: 128
  iterations: 300
  initial_steps: 300
  tasks_per_iteration: 2
  steps_prior: 150
  steps_posterior: 0
  steps_extra_posterior: 150
  train_steps: 300
  replay_capacity: 20000
  checkpoint_every: 10
  seed: 0
  meta_test:
    tasks: 10
    context_episodes: 2
    every: 10
    deterministic: true
  bounds:
    percent: 95
    repeats: 2
