# The make-coffee pilot (pilot_push_button.yaml) with 8 calls per episode instead of 5. Why: the
# learned button starts from the hand's home pose in training, and after a push the hand rests at
# the mug under the button, from where it presses on 3 of 81 z of a grid and mostly knocks the
# mug off the table (`hps_probe --config pilot_push_button.yaml --call 0:0,1,1,1 --skill 1
# --grid 3`). HPS learns to spend a call moving the hand away first (a second push), which the
# 5-call episode cannot afford. Chosen on layout 0 (make_coffee seed 0); evaluated unchanged on
# layouts 3 and 4 (docs/experiments/coffee_skills.md, which also shows that the layout-0 policy's
# second push drags the mug away from the spout before the button: make_coffee does not check it).
# Run:  hps_train --config config/hps/gripper_make_coffee/pilot_push_button_d8.yaml --seed S --out DIR
base: pilot_push_button.yaml
tpamdp:
  max_decisions: 8
