<?xml version="1.0"?>
<package format="2">
  <name>mlps_msgs</name>
  <version>0.1.0</version>
  <description>Messages, actions and services of mlps_ros.</description>
  <maintainer email="dev@mlps-ros.invalid">mlps_ros developers</maintainer>
  <license>BSD-3-Clause</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <depend>std_msgs</depend>
  <depend>actionlib_msgs</depend>
  <exec_depend>message_runtime</exec_depend>
</package>
