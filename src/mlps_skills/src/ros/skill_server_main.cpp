// skill_server: see src/mlps_skills/README.md for its actions, services and parameters.
#include "skill_server.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "skill_server");
  ros::NodeHandle nh, pnh("~");
  try {
    mlps_skills::SkillServer server(nh, pnh, mlps_skills::SkillServer::loadConfig(pnh));
    ros::AsyncSpinner spinner(2);  // observations keep flowing while action callbacks run
    spinner.start();
    ros::waitForShutdown();
  } catch (const std::exception& e) {
    ROS_FATAL("skill_server: %s", e.what());
    return 1;
  }
  return 0;
}
