<?xml version="1.0"?>
<package format="2">
  <name>mlps_sim</name>
  <version>0.1.0</version>
  <description>MuJoCo robots (ant, point, gripper), task families and environments (ROS-free core),
    and sim_node, which serves them to a ROS graph.</description>
  <maintainer email="dev@mlps-ros.invalid">mlps_ros developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <depend>roscpp</depend>
  <depend>nodelet</depend>
  <depend>mlps_msgs</depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>rosgraph_msgs</depend>
  <depend>tf2_ros</depend>
  <depend>rosbag_storage</depend>
  <export>
    <nodelet plugin="${prefix}/nodelet_plugins.xml"/>
  </export>
</package>
