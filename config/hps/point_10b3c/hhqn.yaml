# Ablation HHQN: HPS with two critics (one per level) instead of the joint critic. The two-critic
# update takes the paper's gumbel-softmax sample of k (`expected` needs the joint critic).
# Runs: scripts/run_hps_comparisons.sh config/hps/point_10b3c.
base: base.yaml
agent:
  discrete_update: ~
  critic: two
