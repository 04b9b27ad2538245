// trainer_node: see src/mlps_skills/README.md for its parameters and topics.
#include "trainer_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "trainer_node");
  ros::NodeHandle nh, pnh("~");
  try {
    mlps_skills::TrainerNode node(nh, mlps_skills::TrainerNode::loadConfig(pnh));
    ros::AsyncSpinner spinner(1);  // transitions are queued while a round trains
    spinner.start();
    return node.run();
  } catch (const std::exception& e) {
    ROS_FATAL("trainer_node: %s", e.what());
    return 1;
  }
}
