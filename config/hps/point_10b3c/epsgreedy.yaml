# Ablation: HPS with epsilon-greedy exploration of k instead of gumbel-softmax sampling.
# Runs: scripts/run_hps_comparisons.sh config/hps/point_10b3c.
base: base.yaml
agent:
  exploration: epsilon_greedy
  epsilon_start: 1.0
  epsilon_end: 0.05
  epsilon_decay_steps: 3000
