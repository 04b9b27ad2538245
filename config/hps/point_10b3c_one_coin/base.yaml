# MLPS+HPS on the paper's Ant-mix version of 10b-3c: the gather barriers are gather-one-coin
# (config/families/course_10b3c_one_coin.yaml), with the exploration of
# point_10b3c/epsgreedy_h20_g90.yaml (epsilon-greedy k, uniform z for a random k, 20-call training
# episodes, 30k calls, gamma 0.9). The skills are the shipped two-coin ones: the gather skill
# serves the one-coin barriers (their second coin at x = 0; some grid z solves 98% of one-coin
# tasks, 73% of two-coin ones: docs/experiments/skills_point.md); `--set skills.gather.artifact=artifacts/point/
# gather_one_coin` runs it over the gather-one-coin skill. The files beside it change one thing.
# Skill artifacts: paths relative to this file. Every key is documented in config/hps/README.md.
# Results: docs/experiments/hps_10b3c.md.
seed: 0
env:
  robot: point
  family: course
  family_config: ../../families/course_10b3c_one_coin.yaml
skills:
  - {name: goal, kind: learned, artifact: ../../../artifacts/point/goal, duration: 200}
  - {name: bridge, kind: learned, artifact: ../../../artifacts/point/bridge, duration: 150}
  - {name: gather, kind: learned, artifact: ../../../artifacts/point/gather, duration: 250}
  - {name: box, kind: learned, artifact: ../../../artifacts/point/box, duration: 300}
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
