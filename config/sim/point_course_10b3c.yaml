# The point robot on the 10b-3c obstacle course: 10 barriers from goal, bridge and gather, order
# and hidden parameters fixed by family.config.seed. Sparse reward (+5 per barrier, +100 at the end).
robot:
  name: point
  config_file: ../robots/point.yaml
family:
  name: course
  config_file: ../families/course_10b3c.yaml   # order and parameters fixed by its seed
  config:
    seed: 0
task:
  hidden_params: []      # a course has none: its barriers' parameters come from family.config.seed
seed: 1
mode: lockstep
realtime_factor: 1.0
publish_transitions: true
marker_rate: 1.0
