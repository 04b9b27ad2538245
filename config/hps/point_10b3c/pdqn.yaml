# Baseline MLPS+P-DQN's algorithm (P-DQN: Q(s, k, z) with one z actor for all skills).
# Runs: scripts/run_hps_comparisons.sh config/hps/point_10b3c.
base: base.yaml
agent:
  algorithm: pdqn
  discrete_update: ~
  discrete_entropy: ~
