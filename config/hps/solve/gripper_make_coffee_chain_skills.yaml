# skill_server for `DEMO=make_coffee_pilot make demo` (src/mlps_bringup/launch/solve.launch): the
# skill list of config/hps/gripper_make_coffee/pilot_push_button_chain.yaml (order = k, same
# durations), which the shipped artifacts/hps/gripper_make_coffee_chain_layout4 was trained over:
# the learned push (a pilot policy, artifacts/gripper_pilot/push_bc_iter80) and the chain button
# (artifacts/gripper/button_chain, trained to start with the hand on the mug too), the scripted
# return, reach and pull. Artifact paths are relative to skill_server's config_dir
# (config/skills_server in solve.launch). Keys: src/mlps_skills/README.md.
sim: /sim
action_ns: /skills
skills:
  - {name: push, kind: learned, artifact: ../../artifacts/gripper_pilot/push_bc_iter80, duration: 500}
  - {name: button, kind: learned, artifact: ../../artifacts/gripper/button_chain, duration: 500}
  - {name: return, kind: scripted, controller: coffee_return, duration: 500}
  - {name: reach, kind: scripted, controller: coffee_reach, duration: 500}
  - {name: pull, kind: scripted, controller: coffee_pull, duration: 500}
mode: lockstep
feedback_every: 50        # steps between feedback messages (src/mlps_skills/README.md, "Cost of a call")
clip_z: true
sim_wait: 10.0            # generous: a loaded 2-core machine
step_timeout: 5.0
reset_if_done: false
reload_period: 0.0
