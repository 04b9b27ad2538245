#include "mlps_sim/families/metaworld_reward.h"

#include <algorithm>
#include <cmath>

namespace mlps_sim {
namespace metaworld {

double tolerance(double x, double lo, double hi, double margin) {
  if (x >= lo && x <= hi) return 1.0;
  if (margin <= 0.0) return 0.0;
  const double d = (x < lo ? lo - x : x - hi) / margin;
  // Long tail with value_at_margin 0.1: scale = sqrt(1 / 0.1 - 1) = 3.
  return 1.0 / ((3.0 * d) * (3.0 * d) + 1.0);
}

double hamacher(double a, double b) {
  const double den = a + b - a * b;
  return den > 0.0 ? a * b / den : 0.0;
}

double gripperCaging(const CagingInput& in) {
  // Pads against the object along y (both sides), relative to where the object started.
  double caging_lr[2];
  const double pads[2] = {in.left_pad.y(), in.right_pad.y()};
  for (int i = 0; i < 2; ++i) {
    const double to_obj = std::abs(pads[i] - in.obj.y());
    const double to_init = std::abs(pads[i] - in.obj_init.y());
    const double margin = std::abs(to_init - in.pad_success_thresh);
    caging_lr[i] = tolerance(to_obj, in.obj_radius, in.pad_success_thresh, margin);
  }
  const double caging_y = hamacher(caging_lr[0], caging_lr[1]);

  auto xz = [](const Eigen::Vector3d& v) { return Eigen::Vector2d(v.x(), v.z()); };
  const double xz_margin = (xz(in.obj_init) - xz(in.tcp_init)).norm() - in.xz_thresh;
  const double caging_xz =
      tolerance((xz(in.tcp) - xz(in.obj)).norm(), 0.0, in.xz_thresh, xz_margin);

  const double closed = std::min(std::max(0.0, in.grip_effort), in.desired_gripper_effort) /
                        in.desired_gripper_effort;
  const double caging = hamacher(caging_y, caging_xz);
  const double gripping = caging > 0.97 ? closed : 0.0;
  const double caging_and_gripping = hamacher(caging, gripping);

  const double reach_margin = std::abs((in.obj_init - in.tcp_init).norm() - in.object_reach_radius);
  const double reach =
      tolerance((in.obj - in.tcp).norm(), 0.0, in.object_reach_radius, reach_margin);
  return (caging_and_gripping + reach) / 2.0;
}

}  // namespace metaworld
}  // namespace mlps_sim
