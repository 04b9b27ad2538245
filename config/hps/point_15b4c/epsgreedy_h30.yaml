# 15b-4c with the exploration that solved 10b-3c over the MLPS skills
# (point_10b3c/epsgreedy_h20.yaml): epsilon-greedy k, a uniform z for a random k, epsilon 1 -> 0.1
# over 5k calls and training episodes of up to 30 calls (evaluations keep the task's 15).
# Results: docs/experiments/hps_15b4c.md.
base: base.yaml
agent:
  exploration: epsilon_greedy
  epsilon_start: 1.0
  epsilon_end: 0.1
  epsilon_decay_steps: 5000
  epsilon_random_z: true
train:
  max_decisions: 30
