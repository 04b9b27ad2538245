#include "mlps_sim/robots/point.h"

#include <algorithm>

#include "mlps_sim/models.h"
#include "mlps_sim/mujoco_handles.h"

namespace mlps_sim {

PointRobot::PointRobot(PointConfig cfg) : cfg_(cfg) {}

std::unique_ptr<Robot> PointRobot::create(const ConfigReader& r) {
  PointConfig cfg;
  r.get("reset_noise", cfg.reset_noise, 0.0, 1.0);
  r.rejectUnknownKeys();
  return std::make_unique<PointRobot>(cfg);
}

std::string PointRobot::mjcf() const { return embeddedModel("point"); }

void PointRobot::bind(const mjModel* m) {
  body_ = requireId(m, mjOBJ_BODY, "point");
  auto joint = [&](const char* n, int& q, int& v) {
    int j = requireId(m, mjOBJ_JOINT, n);
    q = m->jnt_qposadr[j];
    v = m->jnt_dofadr[j];
  };
  joint("point_x", qx_, vx_);
  joint("point_y", qy_, vy_);
  joint("point_z", qz_, vz_);
  ux_ = requireId(m, mjOBJ_ACTUATOR, "point_fx");
  uy_ = requireId(m, mjOBJ_ACTUATOR, "point_fy");
}

void PointRobot::reset(const mjModel* m, mjData* d, const Eigen::Vector3d& start, Rng& rng) const {
  std::uniform_real_distribution<double> u(-cfg_.reset_noise, cfg_.reset_noise);
  // Slide joints are offsets from the body's model position (0, 0, 0.5).
  const double* body_pos = m->body_pos + 3 * body_;
  d->qpos[qx_] = start.x() - body_pos[0] + u(rng);
  d->qpos[qy_] = start.y() - body_pos[1] + u(rng);
  d->qpos[qz_] = start.z();
  d->qvel[vx_] = d->qvel[vy_] = d->qvel[vz_] = 0.0;
}

void PointRobot::applyAction(const double* a, const mjModel*, mjData* d) const {
  d->ctrl[ux_] = std::clamp(a[0], -1.0, 1.0);
  d->ctrl[uy_] = std::clamp(a[1], -1.0, 1.0);
}

Eigen::Vector3d PointRobot::basePosition(const mjData* d) const {
  const double* p = d->xpos + 3 * body_;
  return {p[0], p[1], p[2]};
}

Eigen::Vector4d PointRobot::baseOrientation(const mjData*) const { return {1, 0, 0, 0}; }

void PointRobot::translateBase(const mjModel* m, mjData* d, double dx, double dy) const {
  d->qpos[qx_] += dx;
  d->qpos[qy_] += dy;
  mj_kinematics(m, d);
}

void PointRobot::proprio(const mjData* d, double* out) const {
  out[0] = d->xpos[3 * body_ + 2];
  out[1] = d->qvel[vx_];
  out[2] = d->qvel[vy_];
  out[3] = d->qvel[vz_];
}

std::optional<std::string> PointRobot::unhealthy(const mjData*) const { return std::nullopt; }

}  // namespace mlps_sim
