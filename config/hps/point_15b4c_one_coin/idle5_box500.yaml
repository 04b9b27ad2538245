# idle5.yaml with box calls of up to 500 low-level steps (the box family's horizon) instead of
# 300. Traced over the idle5 policies (hps_trace), every call that passed nothing at a box barrier
# had run its 300 steps, and the same policies evaluated with 500 (hps_eval --skill-duration
# box=500) solve more courses within 15 calls; this trains with the duration they are evaluated
# at. The course's step budget (steps_per_barrier 400, 6000 for 15 barriers) is unchanged.
# Results: docs/experiments/hps_15b4c.md.
base: idle5.yaml
skills:
  - {name: goal, kind: learned, artifact: ../../../artifacts/point/goal, duration: 200}
  - {name: bridge, kind: learned, artifact: ../../../artifacts/point/bridge, duration: 150}
  - {name: gather, kind: learned, artifact: ../../../artifacts/point/gather, duration: 250}
  - {name: box, kind: learned, artifact: ../../../artifacts/point/box, duration: 500}
