# MLPS+HPS on the point course 10b-3c: point_10b3c_scripted/base.yaml (same task, agent and
# budget) with the shipped MLPS skills instead of the scripted controllers. Every file beside it
# names a base (this one or another beside it) and changes one thing (config/hps/README.md).
# Skill artifacts: artifacts/point/ (fast profile; artifacts/README.md), paths relative to this file.
# Every key is documented in config/hps/README.md.
seed: 0
env:
  robot: point
  family: course
  family_config: ../../families/course_10b3c.yaml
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
  state_mean: [0.0, 100.0, 5.0]
  state_std: [5.0, 100.0, 5.0]
  # With the paper's one gumbel-softmax sample of k per state in the update, pi_d collapsed onto
  # one skill within ~1000 steps and never left barrier 0 (docs/results/hps_10b3c_scripted/).
  # The exact expectation over k, with an entropy bonus on pi_d, solves the course.
  discrete_update: expected
  discrete_entropy: 1.0
train:
  steps: 10000             # the budget of point_10b3c_scripted/base.yaml
  start_steps: 256
  eval_every: 1000
  eval_episodes: 5
  checkpoint_every: 2000
