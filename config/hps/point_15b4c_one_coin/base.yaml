# The paper's Ant-mix 15b-4c (gather-one-coin barriers, config/families/course_15b4c_one_coin.yaml)
# over the shipped MLPS skills, with point_15b4c/epsgreedy_h30.yaml's exploration (epsilon-greedy
# k, a uniform z for a random k, epsilon 1 -> 0.1 over 5k calls, 30-call training episodes) and
# gamma 0.9 (as point_10b3c_one_coin/base.yaml). The files beside it change one thing.
# Skill artifacts: paths relative to this file. Every key is documented in config/hps/README.md.
# Results: docs/experiments/hps_15b4c.md.
seed: 0
env:
  robot: point
  family: course
  family_config: ../../families/course_15b4c_one_coin.yaml
skills:
  - {name: goal, kind: learned, artifact: ../../../artifacts/point/goal, duration: 200}
  - {name: bridge, kind: learned, artifact: ../../../artifacts/point/bridge, duration: 150}
  - {name: gather, kind: learned, artifact: ../../../artifacts/point/gather, duration: 250}
  - {name: box, kind: learned, artifact: ../../../artifacts/point/box, duration: 300}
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
  start_steps: 256
  eval_every: 1000
  eval_episodes: 5
  checkpoint_every: 2000
