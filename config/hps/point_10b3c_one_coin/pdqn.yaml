# MLPS+P-DQN: the task, skills, budget (30k calls), 20-call training episodes and gamma 0.9 of
# base.yaml, with P-DQN (epsilon-greedy k with base.yaml's schedule, Gaussian noise on its
# deterministic z) as the high-level learner. Results: docs/experiments/hps_10b3c.md.
base: base.yaml
agent:
  algorithm: pdqn
  exploration: ~
  epsilon_random_z: ~
  discrete_update: ~
  discrete_entropy: ~
