# forward (gym-style forward locomotion on an open plane): the sanity anchor for plain SAC on the
# Ant. No hidden parameter. Reward per control step: forward_weight * x velocity +
# healthy_reward - ctrl_cost_weight * |ctrl|^2 (gym Ant-v4's terms without contact forces); the
# episode ends when the robot is unhealthy (config/robots/ant.yaml: torso z outside [0.2, 1.0]).
# Observation: the robot's proprioception (Ant: qpos[2:] and qvel, 27 values, as gym).
# Read by mlps_sim::ForwardFamily::create.
horizon: 1000
forward_weight: 1.0
healthy_reward: 1.0
ctrl_cost_weight: 0.5
floor_half_size: 100.0
