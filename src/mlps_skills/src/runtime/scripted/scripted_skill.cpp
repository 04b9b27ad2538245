#include "mlps_skills/scripted_skills.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mlps_skills {

ScriptedSkill::ScriptedSkill(SkillInfo info, double gain) : info_(std::move(info)), gain_(gain) {
  validateInfo(info_);
}

void ScriptedSkill::bind(const mlps_sim::ObsLayout& layout) {
  ix_ = layout.entry("x").start;
  iy_ = layout.entry("y").start;
  // Point proprioception is (z, vx, vy, vz).
  const auto& p = layout.entry("proprio");
  if (p.size < 3) {
    throw std::invalid_argument("skill '" + info_.name + "' needs point proprioception (z, vx, vy, "
                                "vz); the observation's proprio has size " + std::to_string(p.size));
  }
  ivx_ = p.start + 1;
  ivy_ = p.start + 2;
}

void ScriptedSkill::begin(const std::vector<double>& z) {
  validateZ(info_, z, false);
  z_ = z;
}

Eigen::Vector2d ScriptedSkill::position(const std::vector<double>& obs) const {
  if (ix_ < 0) throw std::logic_error("skill '" + info_.name + "' used before bind()");
  return {obs.at(ix_), obs.at(iy_)};
}

Eigen::Vector2d ScriptedSkill::velocity(const std::vector<double>& obs) const {
  return {obs.at(ivx_), obs.at(ivy_)};
}

void ScriptedSkill::goTo(const std::vector<double>& obs, const Eigen::Vector2d& target,
                         std::vector<double>& a, const Eigen::Vector2d& ff) const {
  Eigen::Vector2d u = gain_ * (target - position(obs)) + ff;
  a.assign(2, 0.0);
  a[0] = std::clamp(u.x(), -1.0, 1.0);
  a[1] = std::clamp(u.y(), -1.0, 1.0);
}

// ---- doorway ----
DoorwaySkill::DoorwaySkill(SkillInfo info, DoorwaySkillConfig cfg)
    : ScriptedSkill(std::move(info)), cfg_(cfg) {}

void DoorwaySkill::begin(const std::vector<double>& z) {
  ScriptedSkill::begin(z);
  aligned_ = false;
}

void DoorwaySkill::act(const std::vector<double>& obs, std::vector<double>& a) {
  const Eigen::Vector2d p = position(obs);
  const double door_x = z().at(0) * cfg_.scale;
  if (p.y() > 0.6) {  // through the wall (radius 0.5 past its centre line)
    goTo(obs, {0.0, cfg_.goal_y}, a);
    return;
  }
  // Line up below the door first, so that the pass is straight and never clips the jambs.
  if (!aligned_ && std::abs(p.x() - door_x) < 0.25 && p.y() > -cfg_.approach - 0.5) aligned_ = true;
  if (aligned_) {
    goTo(obs, {door_x, 2.0}, a);
    a[1] = 1.0;
  } else {
    goTo(obs, {door_x, -cfg_.approach}, a);
  }
}

// ---- bridge ----
BridgeSkill::BridgeSkill(SkillInfo info, BridgeSkillConfig cfg)
    : ScriptedSkill(std::move(info)), cfg_(cfg) {}

void BridgeSkill::act(const std::vector<double>& obs, std::vector<double>& a) {
  const Eigen::Vector2d p = position(obs);
  const bool on_bridge = p.y() >= cfg_.bridge_start - 0.5 && p.y() <= cfg_.bridge_end + 0.5;
  if (!on_bridge) {
    goTo(obs, {0.0, p.y() < cfg_.bridge_start ? cfg_.bridge_start + 1.0 : cfg_.goal_y}, a);
    if (p.y() < cfg_.bridge_start && std::abs(p.x()) < 0.3) a[1] = 1.0;
    return;
  }
  // Steady state of the point: velocity = max_speed * force, so cancelling a drift w takes
  // force -w / max_speed; the weak lateral feedback leaves a wrong estimate visibly wrong.
  const double drift = z().at(0) * cfg_.scale * cfg_.drift_scale;
  a.assign(2, 0.0);
  a[0] = std::clamp(-drift / cfg_.max_speed - cfg_.x_gain * p.x(), -1.0, 1.0);
  a[1] = 1.0;
}

// ---- gather ----
GatherSkill::GatherSkill(SkillInfo info, GatherSkillConfig cfg)
    : ScriptedSkill(std::move(info)), cfg_(std::move(cfg)) {
  if (static_cast<int>(cfg_.coin_y.size()) != info_.z_dim) {
    throw std::invalid_argument("skill '" + info_.name + "': coin_y has " +
                                std::to_string(cfg_.coin_y.size()) + " entries; z_dim is " +
                                std::to_string(info_.z_dim));
  }
}

void GatherSkill::bind(const mlps_sim::ObsLayout& layout) {
  ScriptedSkill::bind(layout);
  icoins_ = layout.entry("coins").start;
}

void GatherSkill::act(const std::vector<double>& obs, std::vector<double>& a) {
  const int n = static_cast<int>(std::lround(obs.at(icoins_)));
  if (n < info_.z_dim) {
    goTo(obs, {z().at(n) * cfg_.scale, cfg_.coin_y[n]}, a);
  } else {
    goTo(obs, {0.0, cfg_.goal_y}, a);
  }
}

// ---- box ----
BoxSkill::BoxSkill(SkillInfo info, BoxSkillConfig cfg) : ScriptedSkill(std::move(info)), cfg_(cfg) {}

void BoxSkill::begin(const std::vector<double>& z) {
  ScriptedSkill::begin(z);
  phase_ = 0;
  settle_ = 0;
}

void BoxSkill::act(const std::vector<double>& obs, std::vector<double>& a) {
  const Eigen::Vector2d p = position(obs);
  // Already past the gap (a previous call placed the box): straight to the goal.
  if (phase_ == 0 && p.y() > cfg_.push_until + 1.0) phase_ = 3;
  const Eigen::Vector2d stand(cfg_.box_x, cfg_.stand_y);
  if (phase_ == 0) {
    goTo(obs, stand, a);
    if ((p - stand).norm() < 0.25) phase_ = 1;
  } else if (phase_ == 1) {
    goTo(obs, {cfg_.box_x, cfg_.goal_y}, a);
    a[1] = std::min(a[1], cfg_.push_force);
    if (p.y() >= cfg_.push_until) phase_ = 2;
  } else if (phase_ == 2) {
    goTo(obs, {cfg_.box_x, cfg_.back_y}, a);
    if (++settle_ >= cfg_.settle_steps) phase_ = 3;
  } else {
    goTo(obs, {0.0, cfg_.goal_y}, a);
  }
}

// ---- waypoint ----
WaypointSkill::WaypointSkill(SkillInfo info, WaypointSkillConfig cfg)
    : ScriptedSkill(std::move(info)), cfg_(cfg) {}

void WaypointSkill::begin(const std::vector<double>& z) {
  ScriptedSkill::begin(z);
  started_ = false;
}

void WaypointSkill::act(const std::vector<double>& obs, std::vector<double>& a) {
  if (!started_) {
    target_ = position(obs) + Eigen::Vector2d(z().at(0) * cfg_.scale_x, z().at(1) * cfg_.scale_y);
    started_ = true;
  }
  goTo(obs, target_, a);
}

bool WaypointSkill::finished(const std::vector<double>& obs, const mlps_sim::StepResult& r) const {
  return r.subtask_done || (started_ && (position(obs) - target_).norm() <= cfg_.tolerance);
}

// ---- primitive ----
PrimitiveSkill::PrimitiveSkill(SkillInfo info) : info_(std::move(info)) { validateInfo(info_); }

void PrimitiveSkill::act(const std::vector<double>&, std::vector<double>& a) { a = z_; }

// ---- factory ----
namespace {

struct Defaults {
  int z_dim;
  int duration;
};

Defaults controllerDefaults(const std::string& c) {
  if (c == "doorway") return {1, 150};
  if (c == "bridge") return {1, 150};
  if (c == "gather") return {2, 200};
  if (c == "box") return {0, 200};
  if (c == "waypoint") return {2, 60};
  return {2, 1};  // primitive
}

}  // namespace

std::vector<std::string> scriptedControllerNames() {
  return {"doorway", "bridge", "gather", "box", "waypoint", "primitive"};
}

std::unique_ptr<Skill> makeScriptedSkill(const mlps_sim::ConfigReader& r) {
  SkillInfo info;
  r.get("name", info.name);
  if (info.name.empty()) r.fail("name", "", "a non-empty skill name");
  std::string kind = "scripted";
  r.getChoice("kind", kind, {"scripted"});
  std::string controller;
  r.getChoice("controller", controller, scriptedControllerNames());
  const Defaults d = controllerDefaults(controller);
  int z_dim = d.z_dim;
  if (controller == "primitive") r.get("z_dim", z_dim, 1, 64);
  info.z_dim = z_dim;
  info.kind = z_dim > 0 ? SkillKind::Parameterized : SkillKind::Discrete;
  info.duration = d.duration;
  r.get("duration", info.duration, 1, 1000000);
  info.z_lower.assign(z_dim, -1.0);
  info.z_upper.assign(z_dim, 1.0);
  r.get("z_lower", info.z_lower);
  r.get("z_upper", info.z_upper);
  if (static_cast<int>(info.z_lower.size()) != z_dim) {
    r.fail("z_lower", std::to_string(info.z_lower.size()) + " entries",
           std::to_string(z_dim) + " entries (controller " + controller + ")");
  }
  if (static_cast<int>(info.z_upper.size()) != z_dim) {
    r.fail("z_upper", std::to_string(info.z_upper.size()) + " entries",
           std::to_string(z_dim) + " entries (controller " + controller + ")");
  }
  double gain = 1.0;
  r.get("gain", gain, 0.01, 100.0);

  std::unique_ptr<ScriptedSkill> skill;
  if (controller == "doorway") {
    DoorwaySkillConfig c;
    r.get("scale", c.scale, 0.01, 1000.0);
    r.get("goal_y", c.goal_y, -1000.0, 1000.0);
    r.get("approach", c.approach, 0.6, 100.0);
    skill = std::make_unique<DoorwaySkill>(info, c);
  } else if (controller == "bridge") {
    BridgeSkillConfig c;
    r.get("scale", c.scale, 0.0, 1000.0);
    r.get("goal_y", c.goal_y, -1000.0, 1000.0);
    r.get("bridge_start", c.bridge_start, -1000.0, 1000.0);
    r.get("bridge_end", c.bridge_end, -1000.0, 1000.0);
    r.get("max_speed", c.max_speed, 0.01, 1000.0);
    r.get("drift_scale", c.drift_scale, 0.0, 100.0);
    r.get("x_gain", c.x_gain, 0.0, 100.0);
    skill = std::make_unique<BridgeSkill>(info, c);
  } else if (controller == "gather") {
    GatherSkillConfig c;
    r.get("scale", c.scale, 0.0, 1000.0);
    r.get("coin_y", c.coin_y);
    r.get("goal_y", c.goal_y, -1000.0, 1000.0);
    if (static_cast<int>(c.coin_y.size()) != z_dim) {
      r.fail("coin_y", std::to_string(c.coin_y.size()) + " entries", "2 entries (one per coin)");
    }
    skill = std::make_unique<GatherSkill>(info, c);
  } else if (controller == "box") {
    BoxSkillConfig c;
    r.get("box_x", c.box_x, -1000.0, 1000.0);
    r.get("stand_y", c.stand_y, -1000.0, 1000.0);
    r.get("push_force", c.push_force, 0.01, 1.0);
    r.get("push_until", c.push_until, -1000.0, 1000.0);
    r.get("back_y", c.back_y, -1000.0, 1000.0);
    r.get("settle_steps", c.settle_steps, 0, 100000);
    r.get("goal_y", c.goal_y, -1000.0, 1000.0);
    skill = std::make_unique<BoxSkill>(info, c);
  } else if (controller == "waypoint") {
    WaypointSkillConfig c;
    r.get("scale_x", c.scale_x, 0.0, 1000.0);
    r.get("scale_y", c.scale_y, 0.0, 1000.0);
    r.get("tolerance", c.tolerance, 0.01, 100.0);
    skill = std::make_unique<WaypointSkill>(info, c);
  } else {
    r.rejectUnknownKeys();
    return std::make_unique<PrimitiveSkill>(info);
  }
  skill->setGain(gain);
  r.rejectUnknownKeys();
  return skill;
}

}  // namespace mlps_skills
