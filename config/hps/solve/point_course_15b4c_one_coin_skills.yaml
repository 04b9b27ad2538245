# skill_server for DEMO=15b4c scripts/demo.sh (src/mlps_bringup/launch/solve.launch): the skill list of
# config/hps/point_15b4c_one_coin_gentle/base.yaml
# (order = k, same durations: box calls of up to 500 steps), which the shipped
# artifacts/hps/point_course_15b4c_one_coin_learned_epsgreedy_h30_g90_idle5_box500_fkl_one_coin_gentle
# was trained over. Artifact paths are relative to skill_server's config_dir
# (config/skills_server in solve.launch). Keys: src/mlps_skills/README.md (skill_server).
sim: /sim
action_ns: /skills
skills:
  - {name: goal, kind: learned, artifact: ../../artifacts/point/goal, duration: 200}
  - {name: bridge, kind: learned, artifact: ../../artifacts/point/bridge, duration: 150}
  - {name: gather, kind: learned, artifact: ../../artifacts/point/gather_one_coin, duration: 250}
  - {name: box, kind: learned, artifact: ../../artifacts/point/box_gentle, duration: 500}
mode: lockstep
feedback_every: 50        # steps between feedback messages: each costs a wake-up of every client (in lockstep
                          # 10 steps take well under a ms; src/mlps_skills/README.md, "Cost of a call")
clip_z: true
sim_wait: 10.0            # generous: a loaded 2-core machine
step_timeout: 5.0
reset_if_done: false
reload_period: 0.0
