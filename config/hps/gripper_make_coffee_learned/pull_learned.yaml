# make-coffee over five learned coffee skills: base.yaml with the learned pull
# (artifacts/gripper_pilot/pull_bc_iter210, a pilot: 0.52 on 100 held-out tasks of its family,
# but some z of a 3^4 grid solves 19 of 20) in place of the scripted one. HPS settings unchanged.
base: base.yaml
skills:
  - {name: push, kind: learned, artifact: ../../../artifacts/gripper_pilot/push_bc_iter80, duration: 500, run_to_duration: true}
  - {name: button, kind: learned, artifact: ../../../artifacts/gripper/button_chain, duration: 500}
  - {name: return, kind: learned, artifact: ../../../artifacts/gripper/return, duration: 500}
  - {name: reach, kind: learned, artifact: ../../../artifacts/gripper/reach, duration: 500}
  - {name: pull, kind: learned, artifact: ../../../artifacts/gripper_pilot/pull_bc_iter210, duration: 500}
