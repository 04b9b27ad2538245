# HPS on coffee_smooth (push and pull the mug, alternately, to 12 targets across the table; the
# paper's smoothness task) over the learned push and pull pilots (artifacts/gripper_pilot/: MLPS
# with scripted demonstrations and cloning, beta 0.1; some z solves nearly every held-out task of
# their families), both run to their 500-step duration so that each lets go of the mug and backs
# off as it trained (12 calls = the 6000-step horizon). HPS settings: the scripted experiment's
# (../gripper_coffee_smooth_scripted/base.yaml), unchanged. The smoothness experiment swaps the
# push or pull for variants trained with other beta / kappa (--set skills.push.artifact=...).
base: ../gripper_coffee_smooth_scripted/base.yaml
skills:
  - {name: push, kind: learned, artifact: ../../../artifacts/gripper_pilot/push_bc_iter80, duration: 500, run_to_duration: true}
  - {name: pull, kind: learned, artifact: ../../../artifacts/gripper_pilot/pull_bc_iter210, duration: 500, run_to_duration: true}
