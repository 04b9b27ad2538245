# point_course_10b3c_learned_epsgreedy_h20.yaml with gamma 0.9 instead of 0.99. Why: with
# 20-call training episodes a failed call costs the critic only one step of discount (1% at 0.99,
# a few scaled-reward units against a Q of ~150), because the stochastic policy is expected to
# fix it at the next call; the deterministic evaluation repeats the same failed (k, z) until its
# 10 calls run out (hps_trace of a collapsed final policy: the same gather z at barrier 0 ten
# times). At 0.9 a wasted call costs 10% of the value.
# Skill artifacts: paths relative to this file. Every key is documented in config/hps/README.md.
# Results: docs/RESULTS.md section 3.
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
  - {name: goal, kind: learned, artifact: ../../artifacts/point/goal, duration: 200}
  - {name: bridge, kind: learned, artifact: ../../artifacts/point/bridge, duration: 150}
  - {name: gather, kind: learned, artifact: ../../artifacts/point/gather, duration: 250}
  - {name: box, kind: learned, artifact: ../../artifacts/point/box, duration: 300}
tpamdp:
  state: [x, y_course, barriers]
  max_decisions: 10
agent:
  algorithm: hps
  exploration: epsilon_greedy
  epsilon_start: 1.0
  epsilon_end: 0.1
  epsilon_decay_steps: 5000
  epsilon_random_z: true
  discrete_update: expected
  discrete_entropy: 1.0
  gamma: 0.9
  state_mean: [0.0, 100.0, 5.0]
  state_std: [5.0, 100.0, 5.0]
train:
  steps: 30000
  max_decisions: 20
  start_steps: 256
  eval_every: 1000
  eval_episodes: 5
  checkpoint_every: 2000
