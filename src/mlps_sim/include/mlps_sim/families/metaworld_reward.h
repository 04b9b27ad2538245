// MetaWorld-v2 reward building blocks (reward_utils.tolerance with the long-tail sigmoid,
// hamacher_product, and the gripper caging reward), so our coffee tasks score like MetaWorld's.
#pragma once

#include <Eigen/Core>

namespace mlps_sim {
namespace metaworld {

// 1 inside [lo, hi]; outside, 1 / ((3 d)^2 + 1) with d the distance outside the bounds over
// `margin` (0.1 at one margin away). margin <= 0: 1 inside, 0 outside.
double tolerance(double x, double lo, double hi, double margin);

// Fuzzy AND of two values in [0, 1]: ab / (a + b - ab) (0 when both are 0).
double hamacher(double a, double b);

// Inputs of MetaWorld's _gripper_caging_reward (medium density). The fingers of our gripper
// close along y, as the pads of MetaWorld's Sawyer gripper do.
struct CagingInput {
  Eigen::Vector3d left_pad, right_pad, tcp, tcp_init, obj, obj_init;
  double grip_effort = 0.0;  // the action's grip entry (+ closes)
  double obj_radius = 0.02;
  double pad_success_thresh = 0.05;
  double object_reach_radius = 0.04;
  double xz_thresh = 0.05;
  double desired_gripper_effort = 0.7;
};
// In [0, 1]: (caging-and-gripping + reach) / 2.
double gripperCaging(const CagingInput& in);

}  // namespace metaworld
}  // namespace mlps_sim
