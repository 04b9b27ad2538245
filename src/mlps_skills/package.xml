<?xml version="1.0"?>
<package format="2">
  <name>mlps_skills</name>
  <version>0.1.0</version>
  <description>MLPS learning core (ROS-free): networks, PEARL-style SAC, context encoders, InfoNCE,
    DTW smoothness, replay buffers, parameter bounds and skill artifacts; training and evaluation
    CLIs; later the skill_server and trainer nodes.</description>
  <maintainer email="dev@mlps-ros.invalid">mlps_ros developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>mlps_sim</depend>
  <depend>mlps_msgs</depend>
  <depend>actionlib</depend>
  <depend>std_srvs</depend>
  <depend>rosbag</depend>
  <depend>diagnostic_msgs</depend>
  <exec_depend>rospy</exec_depend>
  <test_depend>rostest</test_depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
