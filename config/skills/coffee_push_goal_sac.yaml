# Learnability check of coffee_push: plain goal-conditioned SAC (latent_dim 0, the goal observed,
# config/families/coffee_push_goal_observed.yaml) at the budget of coffee_push.yaml's `fast`
# profile (same networks, batch, tasks, env and gradient steps). If this solves the push and
# MLPS at the same budget does not, inferring the goal is what fails; if neither does, the
# budget or the task is. docs/experiments/coffee_skills.md says which.
# Train: mlps_train --config config/skills/coffee_push_goal_sac.yaml --out runs/coffee_push_goal_sac
robot: gripper
family: coffee_push
name: push_goal_sac
robot_config: ../robots/gripper.yaml
family_config: ../families/coffee_push_goal_observed.yaml

mlps:
  latent_dim: 0
  encoder_dims: []
  train_tasks: 20
  meta_batch: 8
  hidden: [128, 128]
  lr: 3.0e-4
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
