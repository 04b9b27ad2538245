// Small analytic controllers for the point robot in the obstacle course. Each solves its barrier
// when z matches the barrier's hidden parameter (z = parameter / scale), so they serve as test
// skills with a known optimum and as a hand-designed baseline. All positions are in the frame
// the course observes: x, and y relative to the current barrier's midlane.
#pragma once

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

#include "mlps_skills/skill.h"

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

// doorway(z): door at x = z * scale; approach below the wall, pass, then go to the goal.
struct DoorwaySkillConfig {
  double scale = 10.0;
  double goal_y = 15.0;  // barrier goal relative to the midlane (length - midlane)
  double approach = 1.5;  // stand-off below the wall before passing
};
class DoorwaySkill : public ScriptedSkill {
 public:
  DoorwaySkill(SkillInfo info, DoorwaySkillConfig cfg);
  void begin(const std::vector<double>& z) override;
  void act(const std::vector<double>& obs, std::vector<double>& action) override;

 private:
  DoorwaySkillConfig cfg_;
  bool aligned_ = false;
};

// bridge(z): cross along x = 0 to the goal, counter-steering a wind estimate w = z * scale
// (the family's wind parameter; drift speed w * drift_scale m/s) while on the bridge.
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
  void act(const std::vector<double>& obs, std::vector<double>& action) override;

 private:
  BridgeSkillConfig cfg_;
};

// gather(z1, z2): coin i at x = z_i * scale and y = coin_y[i]; then the goal. Uses the
// observation's coin count to move on.
struct GatherSkillConfig {
  double scale = 4.5;
  std::vector<double> coin_y{-3.0, 3.0};
  double goal_y = 8.0;
};
class GatherSkill : public ScriptedSkill {
 public:
  GatherSkill(SkillInfo info, GatherSkillConfig cfg);
  void bind(const mlps_sim::ObsLayout& layout) override;
  void act(const std::vector<double>& obs, std::vector<double>& action) override;

 private:
  GatherSkillConfig cfg_;
  int icoins_ = -1;
};

// box(): line up behind the box, push it gently (a fast push makes it yaw and jam) until it is
// over the gap, back off while it settles in, then roll over it to the goal. Open loop in the
// box state (the observation has none), so the phases use positions and a settle time.
struct BoxSkillConfig {
  double box_x = 0.0;
  double stand_y = -6.0;     // behind the box, relative to the midlane (box family: box at -4)
  double push_force = 0.5;   // cap on the forward force while pushing
  double push_until = -1.8;  // robot y at which the box is over the gap (gap starts at -1.05)
  double back_y = -3.0;      // where to wait while the box settles
  int settle_steps = 40;
  double goal_y = 8.0;       // box family: length 18 - midlane 10
};
class BoxSkill : public ScriptedSkill {
 public:
  BoxSkill(SkillInfo info, BoxSkillConfig cfg);
  void begin(const std::vector<double>& z) override;
  void act(const std::vector<double>& obs, std::vector<double>& action) override;

 private:
  BoxSkillConfig cfg_;
  int phase_ = 0;
  int settle_ = 0;
};

// waypoint(z): go to the start position + (z0 * scale_x, z1 * scale_y); ends there.
struct WaypointSkillConfig {
  double scale_x = 10.0;
  double scale_y = 10.0;
  double tolerance = 0.5;
};
class WaypointSkill : public ScriptedSkill {
 public:
  WaypointSkill(SkillInfo info, WaypointSkillConfig cfg);
  void begin(const std::vector<double>& z) override;
  void act(const std::vector<double>& obs, std::vector<double>& action) override;
  bool finished(const std::vector<double>& obs, const mlps_sim::StepResult& r) const override;

 private:
  WaypointSkillConfig cfg_;
  bool started_ = false;
  Eigen::Vector2d target_ = Eigen::Vector2d::Zero();
};

// primitive(z): the action is z itself, for one step (T = 1). Flat SAC on the primitive action
// space is HPS over this single skill.
class PrimitiveSkill : public Skill {
 public:
  explicit PrimitiveSkill(SkillInfo info);
  const SkillInfo& info() const override { return info_; }
  void bind(const mlps_sim::ObsLayout&) override {}
  void begin(const std::vector<double>& z) override { z_ = z; }
  void act(const std::vector<double>& obs, std::vector<double>& action) override;

 private:
  SkillInfo info_;
  std::vector<double> z_;
};

// Builds a scripted skill from its YAML entry: {name, kind: scripted, controller, duration,
// z_lower, z_upper, gain, <controller keys>}; rejects unknown keys.
std::unique_ptr<Skill> makeScriptedSkill(const mlps_sim::ConfigReader& cfg);
std::vector<std::string> scriptedControllerNames();

}  // namespace mlps_skills
