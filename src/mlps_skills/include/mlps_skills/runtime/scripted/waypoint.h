// Scripted controller `waypoint` (scripted_skill.h): go to the start position + (z0 * scale_x, z1 *
// scale_y); ends there.
#pragma once

#include "mlps_skills/runtime/scripted/scripted_skill.h"

namespace mlps_skills {

struct WaypointSkillConfig {
  double scale_x = 10.0;
  double scale_y = 10.0;
  double tolerance = 0.5;
};

class WaypointSkill : public ScriptedSkill {
 public:
  WaypointSkill(SkillInfo info, WaypointSkillConfig cfg);
  // Reads scale_x, scale_y, tolerance.
  static std::unique_ptr<Skill> create(const SkillInfo& info, double gain,
                                       const mlps_sim::ConfigReader& entry);
  void begin(const std::vector<double>& z) override;
  void act(const std::vector<double>& obs, std::vector<double>& action) override;
  bool finished(const std::vector<double>& obs, const mlps_sim::StepResult& r) const override;

 private:
  WaypointSkillConfig cfg_;
  bool started_ = false;
  Eigen::Vector2d target_ = Eigen::Vector2d::Zero();
};

}  // namespace mlps_skills
