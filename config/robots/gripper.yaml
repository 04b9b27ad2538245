# gripper (coffee domain, MetaWorld's control scheme): a hand welded to a mocap body plus two
# finger slides driven by one grip effort. Model: src/mlps_sim/models/gripper.xml (timestep
# 0.0025, frame skip 5 -> control dt 0.0125 s). Read by mlps_sim::GripperRobot::create
# (include/mlps_sim/robots/gripper.h). action (4, clipped to +-1) = xyz delta * action_scale
# added to the mocap target (clipped to the workspace box) + grip (+1 closes, -1 opens).
action_scale: 0.01                # m per unit action per control step (MetaWorld: 1/100)
workspace_low: [-0.5, 0.35, 0.02] # hand (TCP) box; z 0.02 keeps the fingertips off the table
workspace_high: [0.5, 1.0, 0.5]
reset_noise: 0.0                  # +- on the start xyz (MetaWorld: none)
