# base.yaml with train.idle_call_penalty 5 (one barrier's reward): a call that passes no barrier
# is stored with reward -5. The h30 policies solve the course with 30 calls in 16-18 of them; with
# 15 allowed, such a wasted call loses it, while in 30-call training episodes it costs only one
# discount factor. A shaping of the paper's sparse reward (training only: evaluations and logged
# returns are unshaped). Results: docs/experiments/hps_15b4c.md.
base: base.yaml
train:
  idle_call_penalty: 5.0
