# Baseline MLPS+P-DQN's algorithm (P-DQN: Q(s, k, z) with one z actor for all skills) on 10b-3c.
# The rest is point_course_10b3c_scripted.yaml (same task, skills, budget); only agent differs.
# Every key is documented in config/hps/README.md. Runs: scripts/run_hps_comparisons.sh.
seed: 0
env:
  robot: point
  family: course
  family_config:           # = config/families/course_10b3c.yaml
    families: [goal, bridge, gather]
    n_barriers: 10
    seed: 0
    reward: sparse
    per_barrier_reward: 5.0
    final_reward: 100.0
    steps_per_barrier: 400
    goal: {}
    bridge: {}
    gather: {}
skills:
  - {name: doorway, kind: scripted, controller: doorway, duration: 150}
  - {name: bridge, kind: scripted, controller: bridge, duration: 150}
  - {name: gather, kind: scripted, controller: gather, duration: 200}
  - {name: box, kind: scripted, controller: box, duration: 250}
tpamdp:
  state: [x, y_course, barriers]
  max_decisions: 10
agent:
  algorithm: pdqn
  state_mean: [0.0, 100.0, 5.0]
  state_std: [5.0, 100.0, 5.0]
train:
  steps: 10000             # the HPS budget of point_course_10b3c_scripted.yaml
  start_steps: 256
  eval_every: 1000
  eval_episodes: 5
  checkpoint_every: 2000
