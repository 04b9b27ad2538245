# base.yaml with training episodes of 15 calls, the evaluation horizon: the h30 policies learned
# to spend a second call on some barriers (a cost of one discount factor when 30 calls are
# allowed), which the 15-call horizon forbids. Results: docs/experiments/hps_15b4c.md.
base: base.yaml
train:
  max_decisions: 15       # training episodes end at the evaluation horizon (tpamdp.max_decisions)
