# Baseline P-DQN (Q(s, k, z) with one z actor for all skills) on make-coffee over the scripted
# coffee skills. Runs: docs/experiments/hps_make_coffee_scripted.sh.
base: base.yaml
agent:
  algorithm: pdqn
  discrete_update: ~
  discrete_entropy: ~
