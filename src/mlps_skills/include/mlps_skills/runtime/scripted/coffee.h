// Scripted controllers `coffee_push`, `coffee_pull`, `coffee_button`, `coffee_reach` and
// `coffee_return` (scripted_skill.h) for the gripper in the coffee scene: saturated go-to moves
// of the hand through a few phases, the way the coffee tests script them. z in [-1, 1]^2 picks the
// target in the plane, target = center + z * half_range (push and pull: the mug's goal; button:
// the button's face), so with the right z each solves its make-coffee subtask; reach and return
// take no z. They read the observation entries hand and mug.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <vector>

#include "mlps_skills/runtime/skill.h"

namespace mlps_skills {

enum class CoffeeMove { Push, Pull, Button, Reach, Return };

struct CoffeeSkillConfig {
  Eigen::Vector2d center{0.0, 0.0};
  Eigen::Vector2d half_range{0.1, 0.1};
  double button_height = 0.3;           // the button's centre above the table
  Eigen::Vector3d home{0.0, 0.4, 0.2};  // `return` goes here (the scene's hand_home)
  double carry_speed = 0.3;             // action saturation with the mug in the hand
  double press_speed = 0.1;
  // Push / pull: hold the grasped mug this high above the table while carrying it (the table's
  // friction makes a dragged mug slip out of the grip on long carries).
  double carry_lift = 0.0;
};

class CoffeeSkill : public Skill {
 public:
  CoffeeSkill(SkillInfo info, CoffeeMove move, CoffeeSkillConfig cfg);
  // Reads center, half_range (push, pull, button), button_height, home, carry_speed,
  // press_speed, carry_lift; the defaults cover the coffee families' ranges.
  static std::unique_ptr<Skill> create(CoffeeMove move, const SkillInfo& info,
                                       const mlps_sim::ConfigReader& entry);
  const SkillInfo& info() const override { return info_; }
  void bind(const mlps_sim::ObsLayout& layout) override;
  void begin(const std::vector<double>& z) override;
  void act(const std::vector<double>& obs, std::vector<double>& action) override;

 private:
  struct Phase {
    // The hand's target, from the observation's hand and mug and the hand at the phase's start.
    std::function<Eigen::Vector3d(const Eigen::Vector3d& hand, const Eigen::Vector3d& mug,
                                  const Eigen::Vector3d& start)>
        target;
    double grip;   // -1 open, +1 closed
    int hold = 0;  // > 0: exactly this many steps; 0: until within 5 mm of the target
    double speed = 1.0;
  };
  Eigen::Vector3d read(const std::vector<double>& obs, int start) const;
  std::vector<Phase> plan(const Eigen::Vector2d& target) const;

  SkillInfo info_;
  CoffeeMove move_;
  CoffeeSkillConfig cfg_;
  int hand_ = -1, mug_ = -1;
  std::vector<Phase> phases_;
  size_t phase_ = 0;
  int phase_steps_ = 0;
  bool phase_started_ = false;
  Eigen::Vector3d phase_start_ = Eigen::Vector3d::Zero();
};

}  // namespace mlps_skills
