# The point robot on the 10b-3c obstacle course: 10 barriers from goal, bridge and gather, order
# and hidden parameters fixed by family.config.seed. Sparse reward (+5 per barrier, +100 at the end).
robot:
  name: point
family:
  name: course
  config:
    families: [goal, bridge, gather]
    n_barriers: 10
    seed: 0
    reward: sparse
    steps_per_barrier: 400   # horizon 4000
task:
  hidden_params: []      # a course has none: its barriers' parameters come from family.config.seed
seed: 1
mode: lockstep
realtime_factor: 1.0
publish_transitions: true
marker_rate: 1.0
