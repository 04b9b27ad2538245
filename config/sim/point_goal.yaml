# sim_node / CLI config: the point robot in the goal (doorway) family. The same file is read by
# command-line tools (yaml-cpp) and loaded into sim_node's private namespace (rosparam); every
# key is validated by mlps_sim::readSimConfig (include/mlps_sim/sim_config.h).
# Relative config_file paths resolve against config_dir, else this file's directory (sim.launch
# sets config_dir to config/sim for rosparam, which does not know where the file was).
robot:
  name: point            # registry name: point, ant, gripper
  config_file: ../robots/point.yaml   # the robot's own section (see its Config struct) ...
  config: {}                          # ... with these keys on top
family:
  name: goal             # registry name: goal, bridge, gather, gather_one_coin, box, course, ...
  config_file: ../families/goal.yaml
  config:
    horizon: 400
task:
  hidden_params: [4.0]   # door_x; leave empty to sample the task from task.seed
  seed: 0
  id: 0                  # carried into Transition messages
seed: 1                  # reset noise of episode e uses seed + e
mode: lockstep           # lockstep: one step per ~command; realtime: timer at control rate x factor
realtime_factor: 1.0
auto_reset: false
publish_transitions: true
publish_tf: true
publish_clock: true
marker_rate: 2.0         # Hz (wall clock); 0 = only at resets
world_frame: world
base_frame: point_base
