# The make-coffee pilot (pilot_push_button.yaml) over the button trained to start from the hand
# holding the mug too (config/skills/coffee_button_chain.yaml, artifacts/gripper/button_chain):
# the 5 calls of the scripted experiment, where the plain button needed an extra call to move the
# hand off the mug first (pilot_push_button_d8.yaml). Layout 0 (make_coffee seed 0), and 3 and 4
# with --set env.family_config.seed=L, as the 8-call pilot ran them.
# Run:  hps_train --config config/hps/gripper_make_coffee/pilot_push_button_chain.yaml --seed S --out DIR
base: pilot_push_button.yaml
skills:
  - {name: push, kind: learned, artifact: ../../../artifacts/gripper_pilot/push_bc_iter80, duration: 500}
  - {name: button, kind: learned, artifact: ../../../artifacts/gripper/button_chain, duration: 500}
  - {name: return, kind: scripted, controller: coffee_return, duration: 500}
  - {name: reach, kind: scripted, controller: coffee_reach, duration: 500}
  - {name: pull, kind: scripted, controller: coffee_pull, duration: 500}
