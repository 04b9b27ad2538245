# trainer_node's skill config (mlps_train's format, config/skills/point_goal.yaml has every key
# documented): the point-goal skill trained from collected transitions, sized for the
# distributed demo and the rostest (4 task ids: two collectors x 2 tasks; small nets so that a
# round of updates takes well under a second on one core). Task ids must be < train_tasks.
robot: point
family: goal
name: point_goal
robot_config: ../robots/point.yaml
family_config: ../families/goal.yaml
duration: 200
mlps:
  train_tasks: 4
  meta_batch: 4
  embedding_batch: 32
  encoder_hidden: [32, 32]
  hidden: [32, 32]
  latent_dim: 2
  batch_size: 32
  steps_prior: 200
  tasks_per_iteration: 1
  replay_capacity: 20000
  seed: 0
