#pragma once

#include "mlps_sim/robot.h"

namespace mlps_sim {

struct PointConfig {
  double reset_noise = 0.1;  // uniform +- noise on the start x, y
};

class PointRobot : public Robot {
 public:
  explicit PointRobot(PointConfig cfg = {});
  static std::unique_ptr<Robot> create(const ConfigReader& cfg);

  std::string name() const override { return "point"; }
  int actionDim() const override { return 2; }
  std::string mjcf() const override;
  int frameSkip() const override { return 5; }
  void bind(const mjModel* model) override;
  void reset(const mjModel* model, mjData* data, const Eigen::Vector3d& start,
             Rng& rng) const override;
  void applyAction(const double* action, const mjModel* model, mjData* data) const override;
  Eigen::Vector3d basePosition(const mjData* data) const override;
  Eigen::Vector4d baseOrientation(const mjData* data) const override;
  void translateBase(const mjModel* model, mjData* data, double dx, double dy) const override;
  int proprioDim() const override { return 4; }  // z, vx, vy, vz
  void proprio(const mjData* data, double* out) const override;
  std::optional<std::string> unhealthy(const mjData* data) const override;

 private:
  PointConfig cfg_;
  int body_ = -1;
  int qx_ = -1, qy_ = -1, qz_ = -1;  // qpos addresses
  int vx_ = -1, vy_ = -1, vz_ = -1;  // qvel addresses
  int ux_ = -1, uy_ = -1;            // actuators
};

}  // namespace mlps_sim
