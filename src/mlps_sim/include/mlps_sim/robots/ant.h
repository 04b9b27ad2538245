// ant: the paper's quadruped (gym-style MJCF in models/ant.xml). Action = 8 hinge torques in
// [-1, 1] (gear 150); proprioception = qpos[2:] (13) + qvel (14).
#pragma once

#include "mlps_sim/robot.h"

namespace mlps_sim {

struct AntConfig {
  double reset_noise_qpos = 0.1;  // qpos + U(-n, n) (gym)
  double reset_noise_qvel = 0.1;  // qvel + n * N(0, 1) (gym)
  double healthy_z_min = 0.2;     // torso height (world z; corridor floors are at z = 0)
  double healthy_z_max = 1.0;
  int frame_skip = 5;
  bool floor_plane = true;         // corridor floors as a plane where solid (Robot::floorPlane)
  bool merge_static_boxes = true;  // abutting walls / floor boxes as one (Robot::mergeStaticBoxes)
};

class AntRobot : public Robot {
 public:
  static constexpr int kNq = 15, kNv = 14, kNu = 8;

  explicit AntRobot(AntConfig cfg = {});
  static std::unique_ptr<Robot> create(const ConfigReader& cfg);

  std::string name() const override { return "ant"; }
  int actionDim() const override { return kNu; }
  std::string mjcf() const override;
  int frameSkip() const override { return cfg_.frame_skip; }
  void bind(const mjModel* model) override;
  void reset(const mjModel* model, mjData* data, const Eigen::Vector3d& start,
             Rng& rng) const override;
  void applyAction(const double* action, const mjModel* model, mjData* data) const override;
  Eigen::Vector3d basePosition(const mjData* data) const override;
  Eigen::Vector4d baseOrientation(const mjData* data) const override;
  void translateBase(const mjModel* model, mjData* data, double dx, double dy) const override;
  int proprioDim() const override { return kNq - 2 + kNv; }
  void proprio(const mjData* data, double* out) const override;
  std::optional<std::string> unhealthy(const mjData* data) const override;
  bool floorPlane() const override { return cfg_.floor_plane; }
  bool mergeStaticBoxes() const override { return cfg_.merge_static_boxes; }

 private:
  AntConfig cfg_;
  // The ant's own qpos/qvel/ctrl ranges in the scene model (other bodies, e.g. a box, may come
  // before or after it).
  int qpos0_ = -1, qvel0_ = -1, ctrl0_ = -1;
  double torso_height_ = 0.75;  // model z of the torso above the floor at the start
};

}  // namespace mlps_sim
