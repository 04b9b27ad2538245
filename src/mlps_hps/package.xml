<?xml version="1.0"?>
<package format="2">
  <name>mlps_hps</name>
  <version>0.1.0</version>
  <description>HPS (ROS-free core): the temporally-extended PAMDP over fixed skills, the HPS agent
    (gumbel-softmax pi_d, SAC pi_c, one joint critic) and the PAMDP baselines (P-DQN, HyAR, HHQN,
    epsilon-greedy, flat SAC); hps_train / hps_eval CLIs; hps_node (solves a task through
    skill_server's action servers).</description>
  <maintainer email="dev@mlps-ros.invalid">mlps_ros developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>mlps_sim</depend>
  <depend>mlps_skills</depend>
  <depend>mlps_msgs</depend>
  <depend>actionlib</depend>
  <depend>actionlib_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>std_srvs</depend>
  <depend>diagnostic_msgs</depend>
</package>
