# HPS on a 2-barrier doorway course with scripted skills: the TPAMDP whose optimum is known
# (doorway with z = door_x / 10 at each barrier: return 5 + 5 + 100 = 110 in 2 decisions).
# Used by the learning test (src/mlps_hps/test/test_learning.cpp) and bench_hps; the files beside
# it name `base: base.yaml` and change one thing. Every key is documented in config/hps/README.md.
seed: 0
env:
  robot: point
  robot_config: {}
  family: doors            # N doorway barriers with the course's sparse reward (mlps_hps)
  family_config:
    barriers: 2
    horizon: 1000          # low-level steps per episode
    reward: sparse
  task_params: [6.0, -4.0] # the fixed hidden parameters: door x of each barrier
skills:                    # order = k
  - {name: doorway, kind: scripted, controller: doorway, duration: 120}
  - {name: waypoint, kind: scripted, controller: waypoint, duration: 60}
tpamdp:
  state: [x, y_course, barriers]
  max_decisions: 4
agent:
  algorithm: hps
  state_mean: [0.0, 25.0, 1.0]
  state_std: [5.0, 25.0, 1.0]
train:
  steps: 1500
  start_steps: 128
  batch_size: 128
  updates_per_step: 1
  replay_size: 100000
  eval_every: 250
  eval_episodes: 3
  checkpoint_every: 500
