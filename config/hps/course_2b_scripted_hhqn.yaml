# Ablation: HPS with HHQN-style two critics (Q(s, k) for pi_d, Q(s, k, z) for pi_c).
# Every key is documented in config/hps/README.md.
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
  critic: two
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
