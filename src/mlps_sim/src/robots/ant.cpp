#include "mlps_sim/robots/ant.h"

#include <algorithm>
#include <cmath>

#include "mlps_sim/models.h"
#include "mlps_sim/mujoco_handles.h"

namespace mlps_sim {

AntRobot::AntRobot(AntConfig cfg) : cfg_(cfg) {}

std::unique_ptr<Robot> AntRobot::create(const ConfigReader& r) {
  AntConfig cfg;
  r.get("reset_noise_qpos", cfg.reset_noise_qpos, 0.0, 1.0);
  r.get("reset_noise_qvel", cfg.reset_noise_qvel, 0.0, 10.0);
  r.get("healthy_z_min", cfg.healthy_z_min, 0.0, 10.0);
  r.get("healthy_z_max", cfg.healthy_z_max, 0.0, 10.0);
  r.get("frame_skip", cfg.frame_skip, 1, 100);
  r.get("floor_plane", cfg.floor_plane);
  r.get("merge_static_boxes", cfg.merge_static_boxes);
  if (cfg.healthy_z_min >= cfg.healthy_z_max) {
    r.fail("healthy_z_max", std::to_string(cfg.healthy_z_max),
           "must exceed healthy_z_min = " + std::to_string(cfg.healthy_z_min));
  }
  r.rejectUnknownKeys();
  return std::make_unique<AntRobot>(cfg);
}

std::string AntRobot::mjcf() const { return embeddedModel("ant"); }

void AntRobot::bind(const mjModel* m) {
  const int root = requireId(m, mjOBJ_JOINT, "ant_root");
  qpos0_ = m->jnt_qposadr[root];
  qvel0_ = m->jnt_dofadr[root];
  ctrl0_ = requireId(m, mjOBJ_ACTUATOR, "ant_fl_hip_motor");
  // The model writes the legs right after the root and the motors in one block; check it, since
  // proprio() and applyAction() copy contiguous ranges.
  const int last = requireId(m, mjOBJ_JOINT, "ant_br_ankle");
  if (m->jnt_qposadr[last] != qpos0_ + kNq - 1 || m->jnt_dofadr[last] != qvel0_ + kNv - 1 ||
      requireId(m, mjOBJ_ACTUATOR, "ant_br_ankle_motor") != ctrl0_ + kNu - 1) {
    throw std::runtime_error("ant model: joints or motors are not contiguous");
  }
  torso_height_ = m->qpos0[qpos0_ + 2];
}

void AntRobot::reset(const mjModel* m, mjData* d, const Eigen::Vector3d& start, Rng& rng) const {
  std::uniform_real_distribution<double> u(-cfg_.reset_noise_qpos, cfg_.reset_noise_qpos);
  std::normal_distribution<double> n(0.0, 1.0);
  double* q = d->qpos + qpos0_;
  for (int i = 0; i < kNq; ++i) q[i] = m->qpos0[qpos0_ + i];
  q[0] = start.x();
  q[1] = start.y();
  q[2] = start.z() + torso_height_;
  // Noise on every coordinate, the root quaternion included (as gym); MuJoCo normalises it.
  for (int i = 0; i < kNq; ++i) q[i] += u(rng);
  mju_normalize4(q + 3);
  for (int i = 0; i < kNv; ++i) d->qvel[qvel0_ + i] = cfg_.reset_noise_qvel * n(rng);
}

void AntRobot::applyAction(const double* a, const mjModel*, mjData* d) const {
  for (int i = 0; i < kNu; ++i) d->ctrl[ctrl0_ + i] = std::clamp(a[i], -1.0, 1.0);
}

Eigen::Vector3d AntRobot::basePosition(const mjData* d) const {
  const double* q = d->qpos + qpos0_;
  return {q[0], q[1], q[2]};
}

Eigen::Vector4d AntRobot::baseOrientation(const mjData* d) const {
  const double* q = d->qpos + qpos0_ + 3;
  return {q[0], q[1], q[2], q[3]};
}

void AntRobot::translateBase(const mjModel* m, mjData* d, double dx, double dy) const {
  d->qpos[qpos0_] += dx;
  d->qpos[qpos0_ + 1] += dy;
  mj_kinematics(m, d);
}

void AntRobot::proprio(const mjData* d, double* out) const {
  std::copy(d->qpos + qpos0_ + 2, d->qpos + qpos0_ + kNq, out);
  std::copy(d->qvel + qvel0_, d->qvel + qvel0_ + kNv, out + kNq - 2);
}

std::optional<std::string> AntRobot::unhealthy(const mjData* d) const {
  const double z = d->qpos[qpos0_ + 2];
  // NaN fails both comparisons, so test for the healthy range rather than its complement.
  if (!(z >= cfg_.healthy_z_min && z <= cfg_.healthy_z_max)) return std::string("unhealthy");
  return std::nullopt;
}

}  // namespace mlps_sim
