// sim_node: see src/mlps_sim/README.md for its topics, services and parameters.
#include "sim_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_node");
  ros::NodeHandle nh, pnh("~");
  try {
    mlps_sim::SimNode node(nh, pnh, mlps_sim::SimNode::loadConfig(pnh));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL("sim_node: %s", e.what());
    return 1;
  }
  return 0;
}
