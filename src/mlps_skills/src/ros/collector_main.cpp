// collector: see src/mlps_skills/README.md for its parameters.
#include "collector.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "collector");
  ros::NodeHandle nh, pnh("~");
  try {
    mlps_skills::Collector c(nh, mlps_skills::Collector::loadConfig(pnh));
    ros::AsyncSpinner spinner(1);
    spinner.start();
    return c.run();
  } catch (const std::exception& e) {
    ROS_FATAL("collector: %s", e.what());
    return 1;
  }
}
