#include "mlps_skills/runtime/scripted/doorway.h"

#include <cmath>

namespace mlps_skills {

DoorwaySkill::DoorwaySkill(SkillInfo info, DoorwaySkillConfig cfg)
    : ScriptedSkill(std::move(info)), cfg_(cfg) {}

std::unique_ptr<Skill> DoorwaySkill::create(const SkillInfo& info, double gain,
                                            const mlps_sim::ConfigReader& r) {
  DoorwaySkillConfig c;
  r.get("scale", c.scale, 0.01, 1000.0);
  r.get("goal_y", c.goal_y, -1000.0, 1000.0);
  r.get("approach", c.approach, 0.6, 100.0);
  auto skill = std::make_unique<DoorwaySkill>(info, c);
  skill->setGain(gain);
  r.rejectUnknownKeys();
  return skill;
}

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

}  // namespace mlps_skills
