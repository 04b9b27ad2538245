# MLPS+HPS on the 2-barrier point course (goal + bridge): base.yaml with the shipped MLPS skills
# instead of the scripted controllers, and the expected update of point_10b3c_scripted/base.yaml
# (config/hps/README.md says why). The experiment of the shipped artifacts/hps/point_course_2b_learned.
# Skill artifacts: artifacts/point/ (fast profile; artifacts/README.md), paths relative to this file.
base: base.yaml
skills:                    # order = k; the paper's ant-mix skill set
  - {name: goal, kind: learned, artifact: ../../../artifacts/point/goal, duration: 200}
  - {name: bridge, kind: learned, artifact: ../../../artifacts/point/bridge, duration: 150}
  - {name: gather, kind: learned, artifact: ../../../artifacts/point/gather, duration: 250}
  - {name: box, kind: learned, artifact: ../../../artifacts/point/box, duration: 300}
agent:
  discrete_update: expected
  discrete_entropy: 1.0
