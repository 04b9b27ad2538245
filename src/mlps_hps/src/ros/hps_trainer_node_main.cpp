// hps_trainer_node: see src/mlps_hps/README.md.
#include "hps_trainer_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "hps_trainer_node");
  ros::NodeHandle nh, pnh("~");
  ros::AsyncSpinner spinner(1);  // transitions queue up while the main thread trains
  spinner.start();
  try {
    mlps_hps::HpsTrainerNode node(nh, mlps_hps::HpsTrainerNode::loadConfig(pnh));
    return node.run();
  } catch (const std::exception& e) {
    ROS_FATAL("hps_trainer_node: %s", e.what());
    return 1;
  }
}
