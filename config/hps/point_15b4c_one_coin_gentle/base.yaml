# The experiment of the shipped 15b-4c policy (artifacts/hps/point_course_15b4c_one_coin_learned_
# epsgreedy_h30_g90_idle5_box500_fkl_one_coin_gentle; ShippedHpsArtifacts evaluates it against this
# file, `DEMO=15b4c`): point_15b4c_one_coin/idle5_box500_fkl.yaml over the gather-one-coin skill
# (artifacts/point/gather_one_coin) and the 3/4-force box skill (artifacts/point/box_gentle) in
# place of gather and box, seed 1, 30k calls. Written out in full (not as an overlay) because the
# shipped policy was trained on it.
# Skill artifacts: paths relative to this file. Every key is documented in config/hps/README.md.
# Results: docs/experiments/hps_15b4c.md.
seed: 1
env:
  robot: point
  family: course
  family_config: ../../families/course_15b4c_one_coin.yaml
skills:
  - {name: goal, kind: learned, artifact: ../../../artifacts/point/goal, duration: 200}
  - {name: bridge, kind: learned, artifact: ../../../artifacts/point/bridge, duration: 150}
  - {name: gather, kind: learned, artifact: ../../../artifacts/point/gather_one_coin, duration: 250}
  - {name: box, kind: learned, artifact: ../../../artifacts/point/box_gentle, duration: 500}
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
  discrete_loss: forward_kl
  gamma: 0.9
train:
  steps: 30000
  max_decisions: 30
  idle_call_penalty: 5.0
  start_steps: 256
  eval_every: 1000
  eval_episodes: 5
  checkpoint_every: 2000
