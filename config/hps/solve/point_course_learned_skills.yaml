# skill_server for src/mlps_bringup/launch/solve.launch with the shipped MLPS skills (artifacts/point/): the skill
# list of config/hps/point_course_{2b,10b3c}_learned*.yaml (order = k, same durations), which the
# shipped HPS artifacts artifacts/hps/point_course_{2b,10b3c}_learned were trained over. Artifact
# paths are relative to skill_server's config_dir (config/skills_server in solve.launch).
# Keys: src/mlps_skills/README.md (skill_server).
sim: /sim
action_ns: /skills
skills:
  - {name: goal, kind: learned, artifact: ../../artifacts/point/goal, duration: 200}
  - {name: bridge, kind: learned, artifact: ../../artifacts/point/bridge, duration: 150}
  - {name: gather, kind: learned, artifact: ../../artifacts/point/gather, duration: 250}
  - {name: box, kind: learned, artifact: ../../artifacts/point/box, duration: 300}
mode: lockstep
feedback_every: 50        # steps between feedback messages: each costs a wake-up of every client (in lockstep
                          # 10 steps take well under a ms; src/mlps_skills/README.md, "Cost of a call")
clip_z: true
sim_wait: 10.0            # generous: a loaded 2-core machine
step_timeout: 5.0
reset_if_done: false
reload_period: 0.0
