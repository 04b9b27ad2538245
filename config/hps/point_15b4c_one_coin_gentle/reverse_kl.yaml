# The experiment of the reverse-KL 15b-4c policy shipped before the forward-KL one (seed 0,
# 0.95 / 0.94): base.yaml with discrete SAC's reverse KL (no agent.discrete_loss), seed 0 and
# 60k calls (30k, then resumed to 60k with hps_train --resume --steps 60000).
# Results: docs/experiments/hps_15b4c.md.
base: base.yaml
seed: 0
agent:
  discrete_loss: ~
train:
  steps: 60000
