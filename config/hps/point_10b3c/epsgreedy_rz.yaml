# Exploration variant: epsilon-greedy k with a random k's z drawn uniformly (epsilon_random_z),
# epsilon 1 -> 0.25 over 5k calls, and 30k calls. Results: docs/experiments/hps_10b3c.md.
base: base.yaml
train:
  steps: 30000
agent:
  exploration: epsilon_greedy
  epsilon_start: 1.0
  epsilon_end: 0.25
  epsilon_decay_steps: 5000
  epsilon_random_z: true
