# Baseline: flat SAC from scratch on the primitive actions with the dense course reward. It is
# HPS over the single `primitive` skill (z = the action, T = 1 step): pi_d is trivial and pi_c
# is a SAC actor on the full observation. Every key is documented in config/hps/README.md.
seed: 0
env:
  robot: point
  family: course
  family_config:           # = config/families/course_2b.yaml with reward: dense
    families: [goal, bridge]
    order: [goal, bridge]
    seed: 0
    reward: dense
    per_barrier_reward: 5.0
    final_reward: 100.0
    steps_per_barrier: 400
    goal: {}
    bridge: {}
skills:
  - {name: primitive, kind: scripted, controller: primitive, z_dim: 2}
tpamdp:
  state: [x, y, proprio, coins, y_course, barriers]
  max_decisions: 0         # only the env horizon (800 primitive steps)
agent:
  algorithm: hps
  reward_scale: 5.0
  gamma: 0.99
train:
  steps: 200000
  start_steps: 1000
  batch_size: 256
  eval_every: 10000
  eval_episodes: 3
  checkpoint_every: 20000
