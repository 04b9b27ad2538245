// The gripper: a mocap-driven hand with two finger slides (MetaWorld's control scheme).
// action (4, clipped to +-1) = xyz delta * action_scale added to the mocap target, which is
// clipped to the workspace box, + one grip effort (+1 closes, -1 opens).
#pragma once

#include "mlps_sim/robot.h"

namespace mlps_sim {

struct GripperConfig {
  double action_scale = 0.01;  // m of mocap motion per unit action per control step
  Eigen::Vector3d workspace_low{-0.5, 0.35, 0.02};
  Eigen::Vector3d workspace_high{0.5, 1.0, 0.5};
  double reset_noise = 0.0;  // uniform +- noise on the start xyz (MetaWorld: none)
};
GripperConfig readGripperConfig(const ConfigReader& r);

class GripperRobot : public Robot {
 public:
  explicit GripperRobot(GripperConfig cfg = {});
  static std::unique_ptr<Robot> create(const ConfigReader& cfg);

  std::string name() const override { return "gripper"; }
  int actionDim() const override { return 4; }
  std::string mjcf() const override;
  int frameSkip() const override { return 5; }
  void bind(const mjModel* model) override;
  // `start` is the hand (TCP) position itself, not a floor point: the gripper floats.
  void reset(const mjModel* model, mjData* data, const Eigen::Vector3d& start,
             Rng& rng) const override;
  void applyAction(const double* action, const mjModel* model, mjData* data) const override;
  Eigen::Vector3d basePosition(const mjData* data) const override;  // the TCP
  Eigen::Vector4d baseOrientation(const mjData* data) const override;
  void translateBase(const mjModel* model, mjData* data, double dx, double dy) const override;
  int proprioDim() const override { return 4; }  // hand z, opening, left / right finger travel
  void proprio(const mjData* data, double* out) const override;
  std::optional<std::string> unhealthy(const mjData* data) const override;

  // Moves hand and mocap target to `pos` (clipped to the workspace), at rest, fingers open.
  void place(const mjModel* model, mjData* data, const Eigen::Vector3d& pos) const;
  // 1 = fingers fully open, 0 = fully closed (MetaWorld's obs[3]).
  double opening(const mjData* data) const;
  // The grip effort applied this step (the clipped action[3]).
  double gripEffort(const mjData* data) const;
  Eigen::Vector3d leftPad(const mjData* data) const;
  Eigen::Vector3d rightPad(const mjData* data) const;
  Eigen::Vector3d mocapTarget(const mjData* data) const;
  const GripperConfig& config() const { return cfg_; }

 private:
  GripperConfig cfg_;
  int hand_ = -1, mocap_ = -1;
  int qfree_ = -1, vfree_ = -1;
  int qleft_ = -1, qright_ = -1, vleft_ = -1, vright_ = -1;
  int uleft_ = -1, uright_ = -1;
  int sleft_ = -1, sright_ = -1;
  double travel_ = 0.048;
};

}  // namespace mlps_sim
