// hps_node: see src/mlps_hps/README.md for its topics, action and parameters.
#include "hps_node.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "hps_node");
  ros::NodeHandle nh, pnh("~");
  ros::AsyncSpinner spinner(2);  // observations and skill results arrive while a solve waits
  spinner.start();
  try {
    const mlps_hps::HpsNodeConfig cfg = mlps_hps::HpsNode::loadConfig(pnh);
    mlps_hps::HpsNode node(nh, pnh, cfg);
    node.start();
    if (!cfg.solve_on_start) {
      ros::waitForShutdown();
      return 0;
    }
    mlps_msgs::SolveGoal goal;
    goal.reset = true;
    const auto r = node.solve(goal, [] { return !ros::ok(); });
    ROS_INFO("hps_node: RESULT %s return %.1f steps %u reason %s",
             r.success ? "SUCCESS" : "FAILURE", r.total_return, r.steps, r.reason.c_str());
    return r.success ? 0 : 3;
  } catch (const std::exception& e) {
    ROS_FATAL("hps_node: %s", e.what());
    return 1;
  }
}
