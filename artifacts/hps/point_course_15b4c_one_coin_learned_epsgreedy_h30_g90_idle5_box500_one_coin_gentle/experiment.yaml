# point_course_15b4c_one_coin_learned_epsgreedy_h30_g90_idle5.yaml with box calls of up to 500
# low-level steps (the box family's horizon) instead of 300. Traced over the idle5 policies
# (hps_trace), every call that passed nothing at a box barrier had run its 300 steps, and the same
# policies evaluated with 500 (hps_eval --skill-duration box=500) solve more courses within 15
# calls; this trains with the duration they are evaluated at. The course's step budget
# (steps_per_barrier 400, 6000 for 15 barriers) is unchanged.
# Skill artifacts: paths relative to this file. Every key is documented in config/hps/README.md.
# Results: docs/RESULTS.md section 3.
seed: 0
env:
  robot: point
  family: course
  family_config:           # 15b-4c with gather-one-coin barriers (the paper's Ant-mix)
    families: [goal, bridge, gather_one_coin, box]
    n_barriers: 15
    seed: 0
    reward: sparse
    per_barrier_reward: 5.0
    final_reward: 100.0
    steps_per_barrier: 400
    goal: {}
    bridge: {}
    gather_one_coin: {}
    box: {}
skills:
  - {name: goal, kind: learned, artifact: ../../point/goal, duration: 200}
  - {name: bridge, kind: learned, artifact: ../../point/bridge, duration: 150}
  - {name: gather, kind: learned, artifact: ../../point/gather_one_coin, duration: 250}
  - {name: box, kind: learned, artifact: ../../point/box_gentle, duration: 500}
tpamdp:
  state: [x, y_course, barriers]
  max_decisions: 15
agent:
  algorithm: hps
  state_mean: [0.0, 150.0, 7.5]
  state_std: [5.0, 150.0, 7.5]
  exploration: epsilon_greedy
  epsilon_start: 1.0
  epsilon_end: 0.1
  epsilon_decay_steps: 5000
  epsilon_random_z: true
  discrete_update: expected
  discrete_entropy: 1.0
  gamma: 0.9
train:
  steps: 30000
  max_decisions: 30
  idle_call_penalty: 5.0
  start_steps: 256
  eval_every: 1000
  eval_episodes: 5
  checkpoint_every: 2000
