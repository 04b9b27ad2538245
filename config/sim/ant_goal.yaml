# The paper's ant (gear 150, dt 0.01, frame skip 5) in the goal (doorway) family.
robot:
  name: ant
  config:
    reset_noise_qpos: 0.1
    reset_noise_qvel: 0.1
family:
  name: goal
  config:
    horizon: 400
task:
  hidden_params: []      # sampled from task.seed
  seed: 3
seed: 1
mode: lockstep
realtime_factor: 1.0
publish_transitions: true
marker_rate: 2.0
base_frame: ant_base
