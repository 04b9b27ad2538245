#include "mlps_skills/runtime/scripted/waypoint.h"

namespace mlps_skills {

WaypointSkill::WaypointSkill(SkillInfo info, WaypointSkillConfig cfg)
    : ScriptedSkill(std::move(info)), cfg_(cfg) {}

std::unique_ptr<Skill> WaypointSkill::create(const SkillInfo& info, double gain,
                                             const mlps_sim::ConfigReader& r) {
  WaypointSkillConfig c;
  r.get("scale_x", c.scale_x, 0.0, 1000.0);
  r.get("scale_y", c.scale_y, 0.0, 1000.0);
  r.get("tolerance", c.tolerance, 0.01, 100.0);
  auto skill = std::make_unique<WaypointSkill>(info, c);
  skill->setGain(gain);
  r.rejectUnknownKeys();
  return skill;
}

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

}  // namespace mlps_skills
