# base.yaml with the layout fixed to make_coffee's seed 3 (held out while choosing settings), as
# docs/experiments/hps_make_coffee_learned.sh runs it with --set env.family_config.seed=3: the
# experiment of the shipped artifacts/hps/gripper_make_coffee_learned_layout3 (DEMO=make_coffee).
base: base.yaml
env:
  family_config:
    seed: 3
