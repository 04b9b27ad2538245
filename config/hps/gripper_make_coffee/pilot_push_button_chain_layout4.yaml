# The make-coffee pilot over the chain button (pilot_push_button_chain.yaml, 5 calls), layout 4
# (make_coffee's seed 4, never used while choosing settings): the layout fixed, as the pilot runs
# it with --set env.family_config.seed=4. The experiment of the shipped
# artifacts/hps/gripper_make_coffee_chain_layout4 (DEMO=make_coffee_pilot).
base: pilot_push_button_chain.yaml
env:
  family_config:
    seed: 4
