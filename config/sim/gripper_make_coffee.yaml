# sim_node / CLI config: the gripper in make_coffee (push the mug under the machine, press the
# button, return, reach the mug, pull it to the target). Sparse reward: +5 per subtask, +100 at
# the end. Validated by mlps_sim::readSimConfig (include/mlps_sim/sim_config.h).
robot:
  name: gripper
  config_file: ../robots/gripper.yaml
  config: {}
family:
  name: make_coffee
  config_file: ../families/make_coffee.yaml
  config:
    seed: 0              # fixes the mug start, push goal (machine, button) and pull target
task:
  hidden_params: []      # make_coffee has none: its subtasks' parameters come from family.config
  seed: 0
  id: 0
seed: 1
mode: lockstep
realtime_factor: 1.0
auto_reset: false
publish_transitions: true
publish_tf: true
publish_clock: true
marker_rate: 1.0
world_frame: world
base_frame: gripper_base
