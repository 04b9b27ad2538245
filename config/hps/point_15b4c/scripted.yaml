# The paper's 15b-4c course on the point tier with the four scripted course skills: base.yaml's
# task, agent keys (those that solve 10b-3c, point_10b3c_scripted/base.yaml) and budget; measured
# curve and command: docs/results/hps_15b4c_scripted/.
base: base.yaml
skills:
  - {name: doorway, kind: scripted, controller: doorway, duration: 150}
  - {name: bridge, kind: scripted, controller: bridge, duration: 150}
  - {name: gather, kind: scripted, controller: gather, duration: 200}
  - {name: box, kind: scripted, controller: box, duration: 250}
