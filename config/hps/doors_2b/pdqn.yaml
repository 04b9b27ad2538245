# Baseline: P-DQN (Q(s, k, z) with one z actor for all skills) on the 2-door point course.
base: base.yaml
agent:
  algorithm: pdqn
