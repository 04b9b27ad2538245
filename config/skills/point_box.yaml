# Discrete skill Box() for the point robot: no hidden parameter, so z dim 0 and plain SAC
# through the same trainer and artifact format (keys documented in point_goal.yaml).
# Train:  mlps_train --config config/skills/point_box.yaml --out runs/point_box [--profile fast]
robot: point
family: box
name: box
robot_config: ../robots/point.yaml
family_config: ../families/box.yaml

mlps:
  latent_dim: 0           # discrete: no encoder, no InfoNCE / smoothness
  train_tasks: 1
  meta_batch: 1
  tasks_per_iteration: 1
  hidden: [300, 300]
  lr: 3.0e-4
  reward_scale: 20        # as point_goal.yaml (same progress-reward scale; not tuned here)
  encoder_dims: []
  policy_dims: [x, y, proprio, coins]  # barrier-local entries only (point_goal.yaml)
  batch_size: 256
  meta_test: {tasks: 10}

profiles:
  fast:
    hidden: [64, 64]
    iterations: 80
    initial_steps: 1000
    steps_prior: 500
    train_steps: 300
    replay_capacity: 50000
    meta_test: {tasks: 5, every: 10}
