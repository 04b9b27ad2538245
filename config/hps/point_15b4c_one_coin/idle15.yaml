# idle5.yaml with train.idle_call_penalty 15 (three barriers' reward) instead of 5: with the
# penalty of 5, 2 of 4 seeds' policies still made a wasted call per episode at 60k-90k calls
# (16-16.3 calls used with 30 allowed). Results: docs/experiments/hps_15b4c.md.
base: idle5.yaml
train:
  idle_call_penalty: 15.0
