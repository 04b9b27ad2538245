# The paper's 15b-4c course on the point tier: 15 barriers from goal, bridge, gather and box
# (config/families/course_15b4c.yaml), the four scripted course skills, high-level horizon 15
# (a terminal state). The agent keys are those that solve 10b-3c
# (point_course_10b3c_scripted.yaml); measured curve and command: docs/results/hps_15b4c_scripted/.
# Every key is documented in config/hps/README.md.
seed: 0
env:
  robot: point
  family: course
  family_config:           # = config/families/course_15b4c.yaml
    families: [goal, bridge, gather, box]
    n_barriers: 15
    seed: 0
    reward: sparse
    per_barrier_reward: 5.0
    final_reward: 100.0
    steps_per_barrier: 400
    goal: {}
    bridge: {}
    gather: {}
    box: {}
skills:
  - {name: doorway, kind: scripted, controller: doorway, duration: 150}
  - {name: bridge, kind: scripted, controller: bridge, duration: 150}
  - {name: gather, kind: scripted, controller: gather, duration: 200}
  - {name: box, kind: scripted, controller: box, duration: 250}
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
