// box: walls narrow the corridor to a chute that ends in a gap across it; a box at a fixed
// position in the chute must be pushed into the gap (it then fills it flush with the floor)
// before the robot can cross to the goal. No hidden parameter: a discrete skill.
#pragma once

#include "mlps_sim/families/corridor.h"

namespace mlps_sim {

struct BoxConfig {
  double midlane = 10.0;  // centre of the gap
  double length = 18.0;   // goal at (0, length)
  // The box is square in y-z, so it fills the gap flush whether it slides in or tips in on its
  // face; the gap is longer than that square's diagonal (so it cannot wedge) and too long for a
  // point robot at full speed to jump.
  double gap_length = 2.1;     // along y
  double gap_depth = 1.3;      // = box_height: a box in the gap is flush with the floor
  double passage_width = 2.4;  // walls leave this much of the corridor open, all of it gap
  // The walls start here (barrier-local y), so that they guide the box: pushed by a point
  // contact, a free box yaws away and jams; in the chute it cannot turn (its x-y diagonal is
  // wider than the passage).
  double chute_start = 4.0;
  double box_width = 2.2;   // x extent
  double box_length = 1.3;  // y extent
  double box_height = 1.3;
  double box_x = 0.0;  // barrier-local start of the box centre
  double box_y = 6.0;
  double box_mass = 0.5;
  double box_friction = 1.0;  // MuJoCo takes the larger of box and floor (1.0) friction
  double box_bonus = 10.0;    // dense reward when the box drops into the gap
  double goal_bonus = 20.0;
};
BoxConfig readBoxConfig(const ConfigReader& r, const CorridorConfig& corridor);

class BoxBarrier : public Barrier {
 public:
  BoxBarrier(BoxConfig cfg, CorridorConfig corridor);
  std::string family() const override { return "box"; }
  double midlane() const override { return cfg_.midlane; }
  double length() const override { return cfg_.length; }
  void buildScene(double origin_y, const std::string& prefix, Scene& scene) const override;
  void bind(const mjModel* model, const std::string& prefix) override;
  void reset(World& world, double origin_y) override;
  void begin(const Eigen::Vector2d& local) override;
  double step(const World& world, const Eigen::Vector2d& local, bool& passed) override;

  // Box centre in the barrier-local frame (z = world z).
  Eigen::Vector3d boxLocal(const mjData* data) const;
  bool boxInGap(const mjData* data) const;
  bool boxPlaced() const { return box_placed_; }

 private:
  BoxConfig cfg_;
  CorridorConfig corridor_;
  int qpos_ = -1, qvel_ = -1;  // the box's free joint
  double origin_y_ = 0.0;
  bool box_placed_ = false;
  double prev_robot_box_ = 0.0, prev_box_gap_ = 0.0, prev_goal_ = 0.0;
};

class BoxFamily : public TaskFamily {
 public:
  BoxFamily(BoxConfig cfg, CorridorConfig corridor, int horizon);
  static std::unique_ptr<TaskFamily> create(const ConfigReader& cfg);
  std::string name() const override { return "box"; }
  const ParamSpec& paramSpec() const override { return spec_; }
  int horizon() const override { return horizon_; }
  std::unique_ptr<Task> makeTask(const TaskParams& params) const override;

 private:
  BoxConfig cfg_;
  CorridorConfig corridor_;
  int horizon_;
  ParamSpec spec_;  // empty
};

}  // namespace mlps_sim
