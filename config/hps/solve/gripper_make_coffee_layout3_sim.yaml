# sim_node for `DEMO=make_coffee make demo` (src/mlps_bringup/launch/solve.launch): the gripper
# in make_coffee, layout 3 (make_coffee's seed 3: mug start, push goal, machine, button and pull
# target; order push, button, return, reach, pull), the task of
# config/hps/gripper_make_coffee_learned/layout3.yaml and of the shipped
# artifacts/hps/gripper_make_coffee_learned_layout3. Keys: mlps_sim::readSimConfig (as
# config/sim/*.yaml). Relative config_file paths resolve against config/sim.
robot:
  name: gripper
  config_file: ../robots/gripper.yaml
family:
  name: make_coffee
  config_file: ../families/make_coffee.yaml
  config:
    seed: 3              # the layout the shipped policy was trained on
task:
  hidden_params: []      # make_coffee has none: its subtasks' parameters come from its seed
seed: 3
mode: lockstep
realtime_factor: 1.0
auto_reset: false
publish_transitions: false
publish_tf: true
publish_clock: true
marker_rate: 1.0
world_frame: world
base_frame: gripper_base
