# OPML+HPS: base.yaml (the same HPS, budget and episodes) with the parameterized skills of the
# OPML arm (beta 0, otherwise their MLPS twins' trainings): the push's twin
# (artifacts/gripper_pilot/push_opml_bc_iter80, the pilot selection rule: best periodic, iteration
# 80, as the MLPS push) and the chain button's (artifacts/gripper_pilot/button_chain_opml: 0.79 on
# 100 held-out tasks against the MLPS chain buttons' 0.98 and 0.96, so a pilot). Return and
# reach take no z (the smoothness loss has nothing to shape) and the pull is scripted: both arms
# share them.
base: base.yaml
skills:
  - {name: push, kind: learned, artifact: ../../../artifacts/gripper_pilot/push_opml_bc_iter80, duration: 500, run_to_duration: true}
  - {name: button, kind: learned, artifact: ../../../artifacts/gripper_pilot/button_chain_opml, duration: 500}
  - {name: return, kind: learned, artifact: ../../../artifacts/gripper/return, duration: 500}
  - {name: reach, kind: learned, artifact: ../../../artifacts/gripper/reach, duration: 500}
  - {name: pull, kind: scripted, controller: coffee_pull, duration: 500}
