// Small analytic controllers, one per file in this folder: for the point robot in the obstacle
// course and (coffee.h) for the gripper in the coffee scene. Each solves its barrier or subtask
// when z matches the hidden parameter (z = parameter / scale), so they serve as test skills with
// a known optimum and as a hand-designed baseline. The point controllers work in the frame the
// course observes: x, and y relative to the current barrier's midlane.
#pragma once

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "mlps_skills/runtime/skill.h"

namespace mlps_skills {

// Shared parts: the info, the x/y/velocity dims, and a saturating go-to controller.
class ScriptedSkill : public Skill {
 public:
  explicit ScriptedSkill(SkillInfo info, double gain = 1.0);
  const SkillInfo& info() const override { return info_; }
  void bind(const mlps_sim::ObsLayout& layout) override;
  void begin(const std::vector<double>& z) override;
  void setGain(double gain) { gain_ = gain; }

 protected:
  Eigen::Vector2d position(const std::vector<double>& obs) const;
  Eigen::Vector2d velocity(const std::vector<double>& obs) const;
  // Planar force toward `target`, saturated at +-1 per axis, plus an optional feed-forward.
  void goTo(const std::vector<double>& obs, const Eigen::Vector2d& target, std::vector<double>& a,
            const Eigen::Vector2d& feed_forward = Eigen::Vector2d::Zero()) const;
  const std::vector<double>& z() const { return z_; }

  SkillInfo info_;
  double gain_;
  int ix_ = -1, iy_ = -1, ivx_ = -1, ivy_ = -1;

 private:
  std::vector<double> z_;
};

// One `controller` of a scripted skill entry. The factory reads the controller's own keys from
// the entry, builds the skill from the common part (info, gain) and rejects unknown keys.
struct ScriptedController {
  using Factory = std::function<std::unique_ptr<Skill>(const SkillInfo& info, double gain,
                                                       const mlps_sim::ConfigReader& entry)>;
  std::string name;
  int z_dim = 0;           // default z_dim
  int duration = 1;        // default duration T, in steps
  bool z_dim_key = false;  // the entry may set z_dim (primitive)
  Factory create;
  std::string robot = "point";  // the robot whose observation it reads
};

// Every scripted controller, in the order error messages list them (registries.cpp).
const std::vector<ScriptedController>& scriptedControllers();
std::vector<std::string> scriptedControllerNames();

// Builds a scripted skill from its YAML entry: {name, kind: scripted, controller, duration,
// z_lower, z_upper, gain, <controller keys>}; rejects unknown keys.
std::unique_ptr<Skill> makeScriptedSkill(const mlps_sim::ConfigReader& cfg);

}  // namespace mlps_skills
