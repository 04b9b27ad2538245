# OPML+HPS: base.yaml with the OPML goal skill (artifacts/point/goal_opml, beta = 0). Results:
# docs/experiments/hps_10b3c.md.
base: base.yaml
skills:
  - {name: goal, kind: learned, artifact: ../../../artifacts/point/goal_opml, duration: 200}
  - {name: bridge, kind: learned, artifact: ../../../artifacts/point/bridge, duration: 150}
  - {name: gather, kind: learned, artifact: ../../../artifacts/point/gather, duration: 250}
  - {name: box, kind: learned, artifact: ../../../artifacts/point/box, duration: 300}
