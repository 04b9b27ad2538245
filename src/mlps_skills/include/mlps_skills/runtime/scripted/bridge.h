// Scripted controller `bridge` (scripted_skill.h): cross along x = 0 to the goal, counter-steering
// a wind estimate w = z * scale (the family's wind parameter; drift speed w * drift_scale m/s)
// while on the bridge.
#pragma once

#include "mlps_skills/runtime/scripted/scripted_skill.h"

namespace mlps_skills {

struct BridgeSkillConfig {
  double scale = 3.0;
  double goal_y = 16.0;
  double bridge_start = -4.0;  // bridge extent in y relative to the midlane (bridge family:
  double bridge_end = 4.0;     // midlane +- chasm_length / 2)
  double drift_scale = 0.5;    // drift speed per unit of wind (the bridge family's drift_scale)
  double max_speed = 5.0;      // robot speed at full force (point: gear / damping)
  double x_gain = 0.05;        // weak lateral feedback, so that a wrong estimate drifts
};

class BridgeSkill : public ScriptedSkill {
 public:
  BridgeSkill(SkillInfo info, BridgeSkillConfig cfg);
  // Reads scale, goal_y, bridge_start, bridge_end, max_speed, drift_scale, x_gain.
  static std::unique_ptr<Skill> create(const SkillInfo& info, double gain,
                                       const mlps_sim::ConfigReader& entry);
  void act(const std::vector<double>& obs, std::vector<double>& action) override;

 private:
  BridgeSkillConfig cfg_;
};

}  // namespace mlps_skills
