# Baseline P-DQN (Q(s, k, z) with one z actor for all skills) on make-coffee over the learned
# coffee skills (base.yaml). Runs: docs/experiments/hps_make_coffee_learned.sh.
base: base.yaml
agent:
  algorithm: pdqn
  discrete_update: ~
  discrete_entropy: ~
