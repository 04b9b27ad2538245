// Scripted controller `gather` (scripted_skill.h): coin i at x = z_i * scale and y = coin_y[i];
// then the goal. Uses the observation's coin count to move on.
#pragma once

#include "mlps_skills/runtime/scripted/scripted_skill.h"

namespace mlps_skills {

struct GatherSkillConfig {
  double scale = 4.5;
  std::vector<double> coin_y{-3.0, 3.0};
  double goal_y = 8.0;
};

class GatherSkill : public ScriptedSkill {
 public:
  GatherSkill(SkillInfo info, GatherSkillConfig cfg);
  // Reads scale, coin_y (one entry per z dim), goal_y.
  static std::unique_ptr<Skill> create(const SkillInfo& info, double gain,
                                       const mlps_sim::ConfigReader& entry);
  void bind(const mlps_sim::ObsLayout& layout) override;
  void act(const std::vector<double>& obs, std::vector<double>& action) override;

 private:
  GatherSkillConfig cfg_;
  int icoins_ = -1;
};

}  // namespace mlps_skills
