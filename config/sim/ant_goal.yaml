# The paper's ant (gear 150, dt 0.01, frame skip 5) in the goal (doorway) family.
robot:
  name: ant
  config_file: ../robots/ant.yaml
family:
  name: goal
  config_file: ../families/goal.yaml
task:
  hidden_params: []      # sampled from task.seed
  seed: 3
seed: 1
mode: lockstep
realtime_factor: 1.0
publish_transitions: true
marker_rate: 2.0
base_frame: ant_base
