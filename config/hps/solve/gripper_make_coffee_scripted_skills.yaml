# skill_server for `DEMO=make_coffee_scripted make demo` (src/mlps_bringup/launch/solve.launch): the
# five scripted coffee skills (mlps_skills/runtime/scripted/coffee.h) in the order (= k) and with
# the durations of config/hps/gripper_make_coffee_scripted/base.yaml, which the shipped
# artifacts/hps/gripper_make_coffee_scripted_layout1 was trained over. hps_node refuses an
# artifact whose skill list differs from what this server lists. Keys: src/mlps_skills/README.md.
sim: /sim
action_ns: /skills
skills:
  - {name: push, kind: scripted, controller: coffee_push, duration: 500}
  - {name: button, kind: scripted, controller: coffee_button, duration: 500}
  - {name: return, kind: scripted, controller: coffee_return, duration: 500}
  - {name: reach, kind: scripted, controller: coffee_reach, duration: 500}
  - {name: pull, kind: scripted, controller: coffee_pull, duration: 500}
mode: lockstep
feedback_every: 50        # steps between feedback messages: each costs a wake-up of every client (in lockstep
                          # 10 steps take well under a ms; src/mlps_skills/README.md, "Cost of a call")
clip_z: true
sim_wait: 10.0            # generous: a loaded 2-core machine
step_timeout: 5.0
reset_if_done: false
reload_period: 0.0
