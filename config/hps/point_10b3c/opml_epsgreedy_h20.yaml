# OPML+HPS with the exploration that solved 10b-3c over the MLPS skills: epsgreedy_h20.yaml with
# the OPML goal skill (beta = 0). Results: docs/experiments/hps_10b3c.md.
base: epsgreedy_h20.yaml
skills:
  - {name: goal, kind: learned, artifact: ../../../artifacts/point/goal_opml, duration: 200}
  - {name: bridge, kind: learned, artifact: ../../../artifacts/point/bridge, duration: 150}
  - {name: gather, kind: learned, artifact: ../../../artifacts/point/gather, duration: 250}
  - {name: box, kind: learned, artifact: ../../../artifacts/point/box, duration: 300}
