# The make-coffee pilot over the chain button (pilot_push_button_chain.yaml) with the learned push
# run to its whole duration (run_to_duration): past its subtask's end it goes on as it trained,
# lets go of the mug and backs off, instead of leaving it gripped 1.6 cm up for the button.
# After it the chain button presses with the mug upright on 26 of 81 grid z (13 when the push
# call ends at its subtask; docs/experiments/coffee_skills.md).
base: pilot_push_button_chain.yaml
skills:
  - {name: push, kind: learned, artifact: ../../../artifacts/gripper_pilot/push_bc_iter80, duration: 500, run_to_duration: true}
  - {name: button, kind: learned, artifact: ../../../artifacts/gripper/button_chain, duration: 500}
  - {name: return, kind: scripted, controller: coffee_return, duration: 500}
  - {name: reach, kind: scripted, controller: coffee_reach, duration: 500}
  - {name: pull, kind: scripted, controller: coffee_pull, duration: 500}
