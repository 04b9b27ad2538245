#include "mlps_skills/runtime/scripted/gather.h"

#include <cmath>
#include <stdexcept>

namespace mlps_skills {

GatherSkill::GatherSkill(SkillInfo info, GatherSkillConfig cfg)
    : ScriptedSkill(std::move(info)), cfg_(std::move(cfg)) {
  if (static_cast<int>(cfg_.coin_y.size()) != info_.z_dim) {
    throw std::invalid_argument("skill '" + info_.name + "': coin_y has " +
                                std::to_string(cfg_.coin_y.size()) + " entries; z_dim is " +
                                std::to_string(info_.z_dim));
  }
}

std::unique_ptr<Skill> GatherSkill::create(const SkillInfo& info, double gain,
                                           const mlps_sim::ConfigReader& r) {
  GatherSkillConfig c;
  r.get("scale", c.scale, 0.0, 1000.0);
  r.get("coin_y", c.coin_y);
  r.get("goal_y", c.goal_y, -1000.0, 1000.0);
  if (static_cast<int>(c.coin_y.size()) != info.z_dim) {
    r.fail("coin_y", std::to_string(c.coin_y.size()) + " entries", "2 entries (one per coin)");
  }
  auto skill = std::make_unique<GatherSkill>(info, c);
  skill->setGain(gain);
  r.rejectUnknownKeys();
  return skill;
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

}  // namespace mlps_skills
