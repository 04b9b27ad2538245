# skill_server on the point robot in the goal (doorway) family: scripted skills with a known
# optimum (the door of config/sim/point_goal.yaml is at x = 4, so `door` succeeds with z = [0.4]).
# Every key: src/mlps_skills/README.md. Replace `skills` by `skill_dir: <dir of artifacts>`
# (and optionally `skill_order: [names]`) to serve learned skills; k = list order.
sim: /sim                 # namespace of sim_node
action_ns: /skills        # action servers: /skills/<name>
skills:
  - {name: door, kind: scripted, controller: doorway, duration: 300, z_lower: [-1.0], z_upper: [1.0]}
  - {name: go, kind: scripted, controller: waypoint, duration: 80, z_lower: [-1.0, -1.0], z_upper: [1.0, 1.0]}
mode: lockstep            # lockstep (one command per observation) | realtime (sim_node's timer)
feedback_every: 10        # steps between feedback messages
clip_z: true              # z outside the bounds: clip (result message says so) | false: REJECTED
max_steps_limit: 100000   # a goal asking for more steps is REJECTED
sim_wait: 5.0             # s to wait for sim_node before a goal ends ABORTED
step_timeout: 2.0         # s to wait for the observation of a command before ABORTED
reset_if_done: false      # goal while the episode has ended: call <sim>/reset first (else FAILED)
reload_period: 1.0        # s between checks of learned skills' artifacts (0: only ~reload)
diagnostics_period: 1.0   # s between /diagnostics messages (also at every call end; 0: only then)
