# epsgreedy_h20.yaml with gamma 0.9 instead of 0.99. Why: with 20-call training episodes a failed
# call costs the critic only one step of discount (1% at 0.99, a few scaled-reward units against a
# Q of ~150), because the stochastic policy is expected to fix it at the next call; the
# deterministic evaluation repeats the same failed (k, z) until its 10 calls run out (hps_trace of
# a collapsed final policy: the same gather z at barrier 0 ten times). At 0.9 a wasted call costs
# 10% of the value. Results: docs/experiments/hps_10b3c.md.
base: epsgreedy_h20.yaml
agent:
  gamma: 0.9
