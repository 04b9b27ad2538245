# The make-coffee pilot with 8 calls (pilot_push_button_d8.yaml), layout 3 (make_coffee's seed 3,
# never used while choosing settings): the layout fixed, as the pilot runs it with
# --set env.family_config.seed=3. The experiment of the shipped
# artifacts/hps/gripper_make_coffee_pilot_d8_layout3 (DEMO=make_coffee_pilot).
base: pilot_push_button_d8.yaml
env:
  family_config:
    seed: 3
