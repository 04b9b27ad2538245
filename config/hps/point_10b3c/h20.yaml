# Exploration variant: base.yaml (HPS, gumbel-softmax k) with training episodes of up to 20 calls
# (train.max_decisions; evaluations keep the task's 10) and 30k calls.
# Results: docs/experiments/hps_10b3c.md.
base: base.yaml
train:
  steps: 30000
  max_decisions: 20
