#include "mlps_skills/runtime/scripted/bridge.h"

#include <algorithm>
#include <cmath>

namespace mlps_skills {

BridgeSkill::BridgeSkill(SkillInfo info, BridgeSkillConfig cfg)
    : ScriptedSkill(std::move(info)), cfg_(cfg) {}

std::unique_ptr<Skill> BridgeSkill::create(const SkillInfo& info, double gain,
                                           const mlps_sim::ConfigReader& r) {
  BridgeSkillConfig c;
  r.get("scale", c.scale, 0.0, 1000.0);
  r.get("goal_y", c.goal_y, -1000.0, 1000.0);
  r.get("bridge_start", c.bridge_start, -1000.0, 1000.0);
  r.get("bridge_end", c.bridge_end, -1000.0, 1000.0);
  r.get("max_speed", c.max_speed, 0.01, 1000.0);
  r.get("drift_scale", c.drift_scale, 0.0, 100.0);
  r.get("x_gain", c.x_gain, 0.0, 100.0);
  auto skill = std::make_unique<BridgeSkill>(info, c);
  skill->setGain(gain);
  r.rejectUnknownKeys();
  return skill;
}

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

}  // namespace mlps_skills
