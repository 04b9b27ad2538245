# skill_server for `DEMO=make_coffee make demo` (src/mlps_bringup/launch/solve.launch): the
# skill list of config/hps/gripper_make_coffee_learned/base.yaml (order = k, same durations and
# options), which the shipped artifacts/hps/gripper_make_coffee_learned_layout3 was trained over:
# the learned push (a pilot policy, artifacts/gripper_pilot/push_bc_iter80, run to its duration so
# that it lets go of the mug), the chain button (artifacts/gripper/button_chain), the learned
# discrete return and reach (artifacts/gripper/return, artifacts/gripper/reach) and the scripted
# pull. Artifact paths are relative to skill_server's config_dir (config/skills_server in
# solve.launch). Keys: src/mlps_skills/README.md.
sim: /sim
action_ns: /skills
skills:
  - {name: push, kind: learned, artifact: ../../artifacts/gripper_pilot/push_bc_iter80, duration: 500, run_to_duration: true}
  - {name: button, kind: learned, artifact: ../../artifacts/gripper/button_chain, duration: 500}
  - {name: return, kind: learned, artifact: ../../artifacts/gripper/return, duration: 500}
  - {name: reach, kind: learned, artifact: ../../artifacts/gripper/reach, duration: 500}
  - {name: pull, kind: scripted, controller: coffee_pull, duration: 500}
mode: lockstep
feedback_every: 50        # steps between feedback messages (src/mlps_skills/README.md, "Cost of a call")
clip_z: true
sim_wait: 10.0            # generous: a loaded 2-core machine
step_timeout: 5.0
reset_if_done: false
reload_period: 0.0
