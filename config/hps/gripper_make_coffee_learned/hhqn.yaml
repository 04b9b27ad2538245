# Ablation HHQN: HPS with two critics (one per level) instead of the joint critic, the paper's
# one-critic vs two-critics ablation on make-coffee. The two-critic update takes the paper's
# gumbel-softmax sample of k (`expected` needs the joint critic).
# Runs: docs/experiments/hps_make_coffee_learned.sh.
base: base.yaml
agent:
  discrete_update: ~
  critic: two
