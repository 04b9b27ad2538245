# MLPS skill for the point robot on the gather family (keys documented in point_goal.yaml).
# Train:  mlps_train --config config/skills/point_gather.yaml --out runs/point_gather [--profile fast]
robot: point
family: gather
name: gather
robot_config: ../robots/point.yaml
family_config: ../families/gather.yaml

mlps:
  # Table 1, Ant-gather-two-coins.
  train_tasks: 200
  alpha: 10
  beta: 0.1
  kappa: 0.5
  meta_batch: 32
  embedding_batch: 150
  encoder_hidden: [400, 400, 400]
  hidden: [300, 300]
  lr: 3.0e-4
  context_next_obs: true  # as point_goal.yaml: x, y only, progress rewards
  reward_scale: 20        # as point_goal.yaml (same progress-reward scale; not tuned here)
  kl_weight: 0.1
  latent_dim: 2
  encoder_dims: [x, y]
  policy_dims: [x, y, proprio, coins]  # barrier-local entries only (point_goal.yaml)
profiles:
  fast:
    train_tasks: 16
    meta_batch: 8
    embedding_batch: 64
    encoder_hidden: [64, 64, 64]
    hidden: [64, 64]
    batch_size: 128
    iterations: 80
    initial_steps: 300
    tasks_per_iteration: 2
    steps_prior: 150
    steps_extra_posterior: 150
    train_steps: 300
    replay_capacity: 20000
    meta_test: {tasks: 10, every: 10}
    bounds: {repeats: 2}
