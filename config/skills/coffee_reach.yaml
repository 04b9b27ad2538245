# Discrete skill Reach() for the gripper on the reach family: move the hand to the mug,
# wherever make-coffee left it. No hidden parameter, so z dim 0 and plain SAC through the
# same trainer and artifact format (keys documented in point_goal.yaml). The paper learns it
# as a discrete skill (App. A.1).
# Train:  mlps_train --config config/skills/coffee_reach.yaml --profile fast --out runs/coffee_reach
robot: gripper
family: reach
name: reach
robot_config: ../robots/gripper.yaml
family_config: ../families/reach.yaml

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
  # Not the paper's: 8 scripted reaches (from above, fingers open) in the RL replay, cloned by
  # the actor (mlps.demonstrations in point_goal.yaml), over the fast profile:
  # `--profile fast+demos`. Why: without them the policy settles beside the mug at table height,
  # 5.5 cm from its centre, where the reward is nearly flat (coffee_skills.md, "Reach and return").
  demos:
    demonstrations:
      episodes: 8
      action_noise: 0.05
      task_params: []
      bc_weight: 0.4
      q_filter: false
      controller: {name: reach_demo, kind: scripted, controller: coffee_reach}
