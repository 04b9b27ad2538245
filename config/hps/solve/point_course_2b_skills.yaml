# skill_server for src/mlps_bringup/launch/solve.launch: the four scripted point skills of the obstacle course,
# in the order (= k), with the durations and bounds, of config/hps/point_2b/base.yaml.
# hps_node refuses an artifact whose skill list differs from what this server lists.
# Keys: src/mlps_skills/README.md (skill_server).
sim: /sim
action_ns: /skills
skills:
  - {name: doorway, kind: scripted, controller: doorway, duration: 150}
  - {name: bridge, kind: scripted, controller: bridge, duration: 150}
  - {name: gather, kind: scripted, controller: gather, duration: 200}
  - {name: box, kind: scripted, controller: box, duration: 250}
mode: lockstep
feedback_every: 50        # steps between feedback messages: each costs a wake-up of every client (in lockstep
                          # 10 steps take well under a ms; src/mlps_skills/README.md, "Cost of a call")
clip_z: true
sim_wait: 10.0            # generous: a loaded 2-core machine
step_timeout: 5.0
reset_if_done: false
reload_period: 0.0
