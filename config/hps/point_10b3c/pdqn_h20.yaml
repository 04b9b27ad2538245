# P-DQN (pdqn.yaml) with the budget and training horizon of epsgreedy_h20.yaml (30k calls,
# training episodes of up to 20 calls; evaluations keep the task's 10): the comparison for the HPS
# variant that solved 10b-3c. P-DQN already explores with an epsilon-random k and noisy parameters.
# Results: docs/experiments/hps_10b3c.md.
base: pdqn.yaml
train:
  steps: 30000
  max_decisions: 20
