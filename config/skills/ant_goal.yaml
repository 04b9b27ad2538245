# MLPS skill Goal(z in R^2) for the Ant on the goal (doorway) family: the paper's full-scale
# hyperparameters (Table 1, Ant-goal, and App. A.1). Keys documented in point_goal.yaml; keys not
# set here take the trainer's defaults. The encoder and the DTW loss see the Ant's x, y only.
# Train:  mlps_train --config config/skills/ant_goal.yaml --profile pilot --out runs/ant_goal
# The pilot's plan, budget and what it decided: docs/experiments/ant_tier.md.
robot: ant
family: goal
name: goal
robot_config: ../robots/ant.yaml
family_config: ../families/goal.yaml

mlps:
  # --- the paper's values (Table 1, Ant-goal; App. A.1) ---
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
  # --- ours: as the point goal skill (point_goal.yaml says why) ---
  context_next_obs: false
  context_obs_delta: true
  context_step_scale: own
  context_clip: 5
  # Not tuned (the paper gives none): the reward is progress in metres, about 0.05 per control
  # step at 1 m/s, where gym's Ant reward (the SAC anchor, ant_forward.yaml, scale 5) is about
  # 1 (healthy) + 1 per step; 100 puts a 1 m/s walk at the anchor's scaled reward per step.
  reward_scale: 100
  batch_size: 256
  iterations: 1000
  initial_steps: 2000     # per training task, z from the prior
  tasks_per_iteration: 5
  steps_prior: 400        # one episode (the horizon)
  steps_extra_posterior: 600
  train_steps: 2000
  replay_capacity: 100000
  checkpoint_every: 5
  meta_test: {tasks: 20, context_episodes: 2, every: 10, deterministic: true}
profiles:
  # A two-core budget (named as such, not the paper's): the paper's network and encoder sizes
  # and 100 training tasks, half its meta-batch and RL batch, one gradient step per 1.6 env steps.
  # 300 iterations = 480k env steps and 300k gradient steps; the plan and its wall time are in
  # docs/experiments/ant_tier.md. Its curve decides the profile of the other Ant skills.
  pilot:
    meta_batch: 8
    batch_size: 128
    iterations: 300
    initial_steps: 400
    tasks_per_iteration: 2
    steps_prior: 400
    steps_extra_posterior: 400
    train_steps: 1000
    replay_capacity: 20000
    meta_test: {tasks: 10, every: 10}
    bounds: {repeats: 2}
