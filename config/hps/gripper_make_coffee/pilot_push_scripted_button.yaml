# The make-coffee pilot (pilot_push_button.yaml) with the scripted button in place of the learned
# one: a probe of what the learned push leaves (`hps_probe --config THIS --call 0:0,1,1,1 --skill 1
# --grid 3`). The scripted button tips the mug over there too (docs/experiments/coffee_skills.md).
base: pilot_push_button.yaml
skills:
  - {name: push, kind: learned, artifact: ../../../artifacts/gripper_pilot/push_bc_iter80, duration: 500}
  - {name: button, kind: scripted, controller: coffee_button, duration: 500}
  - {name: return, kind: scripted, controller: coffee_return, duration: 500}
  - {name: reach, kind: scripted, controller: coffee_reach, duration: 500}
  - {name: pull, kind: scripted, controller: coffee_pull, duration: 500}
