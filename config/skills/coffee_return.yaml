# Discrete skill Return() for the gripper on the return family: move the hand back to its
# home above the table. No hidden parameter, so z dim 0 and plain SAC through the
# same trainer and artifact format (keys documented in point_goal.yaml). The paper learns it
# as a discrete skill (App. A.1).
# Train:  mlps_train --config config/skills/coffee_return.yaml --profile fast --out runs/coffee_return
robot: gripper
family: return
name: return
robot_config: ../robots/gripper.yaml
family_config: ../families/return.yaml

mlps:
  latent_dim: 0           # discrete: no encoder, no InfoNCE / smoothness
  train_tasks: 1
  meta_batch: 1
  tasks_per_iteration: 1
  encoder_dims: []
  hidden: [300, 300]      # the paper's actor and critic sizes
  lr: 3.0e-4
  batch_size: 256
  obs_std_floor: 0.02     # table-top units, as the coffee skills (coffee_skills.md)
  iterations: 100
  initial_steps: 2000
  steps_prior: 1000       # two episodes
  train_steps: 1000
  replay_capacity: 200000
  meta_test: {tasks: 20, every: 10}

profiles:
  # A two-core budget (named as such): smaller networks, 100k env steps.
  fast:
    hidden: [128, 128]
    iterations: 100
    initial_steps: 1000
    replay_capacity: 50000
    meta_test: {tasks: 10, every: 10}
