// Scripted controller `box` (scripted_skill.h): line up behind the box, push it gently (a fast push
// makes it yaw and jam) until it is over the gap, back off while it settles in, then roll over it
// to the goal. Open loop in the box state (the observation has none), so the phases use positions
// and a settle time.
#pragma once

#include "mlps_skills/runtime/scripted/scripted_skill.h"

namespace mlps_skills {

struct BoxSkillConfig {
  double box_x = 0.0;
  double stand_y = -6.0;     // behind the box, relative to the midlane (box family: box at -4)
  double push_force = 0.5;   // cap on the forward force while pushing
  double push_until = -1.8;  // robot y at which the box is over the gap (gap starts at -1.05)
  double back_y = -3.0;      // where to wait while the box settles
  int settle_steps = 40;
  double goal_y = 8.0;  // box family: length 18 - midlane 10
};

class BoxSkill : public ScriptedSkill {
 public:
  BoxSkill(SkillInfo info, BoxSkillConfig cfg);
  // Reads box_x, stand_y, push_force, push_until, back_y, settle_steps, goal_y.
  static std::unique_ptr<Skill> create(const SkillInfo& info, double gain,
                                       const mlps_sim::ConfigReader& entry);
  void begin(const std::vector<double>& z) override;
  void act(const std::vector<double>& obs, std::vector<double>& action) override;

 private:
  BoxSkillConfig cfg_;
  int phase_ = 0;
  int settle_ = 0;
};

}  // namespace mlps_skills
