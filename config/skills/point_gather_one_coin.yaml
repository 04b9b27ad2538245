# MLPS skill for the point robot on gather-one-coin, the gather barriers of the paper's Ant-mix
# course (only the first coin's x hidden; config/families/gather_one_coin.yaml). Keys documented
# in point_goal.yaml; its context settings (s' - s and the reward at their own scale), which took
# the goal skill from 0.08 to 0.64 meta-test, since here too one hidden x is read off progress.
# Train:  mlps_train --config config/skills/point_gather_one_coin.yaml --profile fast --iterations 600 --out runs/skills/gather_one_coin
robot: point
family: gather_one_coin
name: gather_one_coin
robot_config: ../robots/point.yaml
family_config: ../families/gather_one_coin.yaml

mlps:
  # Table 1, Ant-gather-one-coin.
  train_tasks: 100
  alpha: 10
  beta: 1
  kappa: 0.5
  meta_batch: 16
  embedding_batch: 100
  encoder_hidden: [400, 400, 400]
  hidden: [300, 300]
  lr: 3.0e-4
  kl_weight: 0.1
  latent_dim: 2
  encoder_dims: [x, y]
  policy_dims: [x, y, proprio, coins]  # barrier-local entries only (point_goal.yaml)
  context_next_obs: false
  context_obs_delta: true
  context_step_scale: own
  context_clip: 5
  reward_scale: 20        # as point_goal.yaml (same progress-reward scale)
profiles:
  fast:                   # as point_goal.yaml's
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
