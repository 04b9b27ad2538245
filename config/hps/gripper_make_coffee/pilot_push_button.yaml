# A pilot of make-coffee over learned coffee skills, before all five exist: HPS (the scripted
# experiment's settings, unchanged) over the learned button (artifacts/gripper/button) and the
# best push policy so far (not shipped: its meta-test is 0.5, but some z solves every held-out
# task; docs/experiments/coffee_skills.md), with the scripted return, reach and pull. It asks
# whether HPS finds the 4-d z of learned skills where the encoder does not.
# Run:  hps_train --config config/hps/gripper_make_coffee/pilot_push_button.yaml --seed S --out DIR
base: ../gripper_make_coffee_scripted/base.yaml
skills:
  - {name: push, kind: learned, artifact: ../../../artifacts/gripper_pilot/push_bc_iter80, duration: 500}
  - {name: button, kind: learned, artifact: ../../../artifacts/gripper/button, duration: 500}
  - {name: return, kind: scripted, controller: coffee_return, duration: 500}
  - {name: reach, kind: scripted, controller: coffee_reach, duration: 500}
  - {name: pull, kind: scripted, controller: coffee_pull, duration: 500}
