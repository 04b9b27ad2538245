# MLPS+HPS on the 2-barrier point course (goal + bridge): point_course_2b_scripted.yaml with the
# shipped MLPS skills instead of the scripted controllers.
# Skill artifacts: artifacts/point/ (fast profile; artifacts/README.md), paths relative to this file.
# Every key is documented in config/hps/README.md.
seed: 0
env:
  robot: point
  family: course
  family_config:           # = config/families/course_2b.yaml
    families: [goal, bridge]
    order: [goal, bridge]
    seed: 0
    reward: sparse
    per_barrier_reward: 5.0
    final_reward: 100.0
    steps_per_barrier: 400
    goal: {}
    bridge: {}
skills:                    # order = k; the paper's ant-mix skill set
  - {name: goal, kind: learned, artifact: ../../artifacts/point/goal, duration: 200}
  - {name: bridge, kind: learned, artifact: ../../artifacts/point/bridge, duration: 150}
  - {name: gather, kind: learned, artifact: ../../artifacts/point/gather, duration: 250}
  - {name: box, kind: learned, artifact: ../../artifacts/point/box, duration: 300}
tpamdp:
  state: [x, y_course, barriers]
  max_decisions: 4
agent:
  algorithm: hps
  state_mean: [0.0, 25.0, 1.0]
  state_std: [5.0, 25.0, 1.0]
  discrete_update: expected  # as point_course_10b3c_scripted.yaml (config/hps/README.md says why)
  discrete_entropy: 1.0
train:
  steps: 3000
  start_steps: 128
  eval_every: 500
  eval_episodes: 3
  checkpoint_every: 1000
