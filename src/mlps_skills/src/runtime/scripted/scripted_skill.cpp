#include "mlps_skills/runtime/scripted/scripted_skill.h"

#include <algorithm>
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
    throw std::invalid_argument("skill '" + info_.name +
                                "' needs point proprioception (z, vx, vy, "
                                "vz); the observation's proprio has size " +
                                std::to_string(p.size));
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

std::vector<std::string> scriptedControllerNames() {
  std::vector<std::string> names;
  for (const auto& c : scriptedControllers()) names.push_back(c.name);
  return names;
}

std::unique_ptr<Skill> makeScriptedSkill(const mlps_sim::ConfigReader& r) {
  SkillInfo info;
  r.get("name", info.name);
  if (info.name.empty()) r.fail("name", "", "a non-empty skill name");
  std::string kind = "scripted";
  r.getChoice("kind", kind, {"scripted"});
  std::string name;
  r.getChoice("controller", name, scriptedControllerNames());
  const ScriptedController& controller =
      *std::find_if(scriptedControllers().begin(), scriptedControllers().end(),
                    [&](const ScriptedController& c) { return c.name == name; });
  int z_dim = controller.z_dim;
  if (controller.z_dim_key) r.get("z_dim", z_dim, 1, 64);
  info.z_dim = z_dim;
  info.kind = z_dim > 0 ? SkillKind::Parameterized : SkillKind::Discrete;
  info.duration = controller.duration;
  r.get("duration", info.duration, 1, 1000000);
  info.z_lower.assign(z_dim, -1.0);
  info.z_upper.assign(z_dim, 1.0);
  r.get("z_lower", info.z_lower);
  r.get("z_upper", info.z_upper);
  if (static_cast<int>(info.z_lower.size()) != z_dim) {
    r.fail("z_lower", std::to_string(info.z_lower.size()) + " entries",
           std::to_string(z_dim) + " entries (controller " + name + ")");
  }
  if (static_cast<int>(info.z_upper.size()) != z_dim) {
    r.fail("z_upper", std::to_string(info.z_upper.size()) + " entries",
           std::to_string(z_dim) + " entries (controller " + name + ")");
  }
  double gain = 1.0;
  r.get("gain", gain, 0.01, 100.0);
  return controller.create(info, gain, r);
}

}  // namespace mlps_skills
