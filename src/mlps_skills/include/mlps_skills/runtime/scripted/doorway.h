// Scripted controller `doorway` (scripted_skill.h): door at x = z * scale; approach below the wall,
// pass, then go to the goal.
#pragma once

#include "mlps_skills/runtime/scripted/scripted_skill.h"

namespace mlps_skills {

struct DoorwaySkillConfig {
  double scale = 10.0;
  double goal_y = 15.0;   // barrier goal relative to the midlane (length - midlane)
  double approach = 1.5;  // stand-off below the wall before passing
};

class DoorwaySkill : public ScriptedSkill {
 public:
  DoorwaySkill(SkillInfo info, DoorwaySkillConfig cfg);
  // Reads scale, goal_y, approach.
  static std::unique_ptr<Skill> create(const SkillInfo& info, double gain,
                                       const mlps_sim::ConfigReader& entry);
  void begin(const std::vector<double>& z) override;
  void act(const std::vector<double>& obs, std::vector<double>& action) override;

 private:
  DoorwaySkillConfig cfg_;
  bool aligned_ = false;
};

}  // namespace mlps_skills
