# The HHQN ablation: base.yaml with two critics (one per level, as HHQN) in place of HPS's joint
# critic; pi_d then takes the gumbel-softmax update, since the expected update needs the joint
# critic. Results: docs/experiments/hps_10b3c.md.
base: base.yaml
agent:
  discrete_update: ~
  critic: two
