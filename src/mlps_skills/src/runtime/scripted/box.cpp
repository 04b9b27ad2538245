#include "mlps_skills/runtime/scripted/box.h"

#include <algorithm>

namespace mlps_skills {

BoxSkill::BoxSkill(SkillInfo info, BoxSkillConfig cfg)
    : ScriptedSkill(std::move(info)), cfg_(cfg) {}

std::unique_ptr<Skill> BoxSkill::create(const SkillInfo& info, double gain,
                                        const mlps_sim::ConfigReader& r) {
  BoxSkillConfig c;
  r.get("box_x", c.box_x, -1000.0, 1000.0);
  r.get("stand_y", c.stand_y, -1000.0, 1000.0);
  r.get("push_force", c.push_force, 0.01, 1.0);
  r.get("push_until", c.push_until, -1000.0, 1000.0);
  r.get("back_y", c.back_y, -1000.0, 1000.0);
  r.get("settle_steps", c.settle_steps, 0, 100000);
  r.get("goal_y", c.goal_y, -1000.0, 1000.0);
  auto skill = std::make_unique<BoxSkill>(info, c);
  skill->setGain(gain);
  r.rejectUnknownKeys();
  return skill;
}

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

}  // namespace mlps_skills
