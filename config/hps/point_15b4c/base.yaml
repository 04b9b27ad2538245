# MLPS+HPS on the point course 15b-4c (adds box): the 10b-3c agent keys, horizon 15, 30k calls,
# with the shipped MLPS skills (point_15b4c/scripted.yaml: the scripted controllers). The files
# beside it change one thing. Skill artifacts: artifacts/point/ (fast profile; artifacts/README.md),
# paths relative to this file. Every key is documented in config/hps/README.md.
seed: 0
env:
  robot: point
  family: course
  family_config: ../../families/course_15b4c.yaml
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
  discrete_update: expected
  discrete_entropy: 1.0
train:
  steps: 30000
  start_steps: 256
  eval_every: 1000
  eval_episodes: 5
  checkpoint_every: 2000
