robot: ant
family: forward
robot_config:
  reset_noise_qpos: 0.1
  reset_noise_qvel: 0.1
  healthy_z_min: 0.2
  healthy_z_max: 1.0
  frame_skip: 5
family_config:
  horizon: 1000
  forward_weight: 1.0
  healthy_reward: 1.0
  ctrl_cost_weight: 0.5
  floor_half_size: 100.0
mlps:
  latent_dim: 0
  train_tasks: 1
  meta_batch: 1
  tasks_per_iteration: 1
  encoder_dims: []
  hidden: [300, 300]
  lr: 3.0e-4
  discount: 0.99
  reward_scale: 5
  batch_size: 256
  iterations: 1000
  initial_steps: 10000
  steps_prior: 1000
  train_steps: 1000
  replay_capacity: 1000000
  checkpoint_every: 10
  meta_test: {tasks: 5, context_episodes: 1, every: 10, deterministic: true}
  seed: 0
