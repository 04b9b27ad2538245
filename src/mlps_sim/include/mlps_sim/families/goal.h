// goal (doorway): a wall across the corridor at the midlane with one doorway whose x is hidden.
#pragma once

#include "mlps_sim/families/corridor.h"

namespace mlps_sim {

struct DoorwayConfig {
  double midlane = 10.0;
  double length = 25.0;  // goal at (0, length)
  double door_width = 3.0;
  double door_bonus = 10.0;
  double goal_bonus = 20.0;
};
DoorwayConfig readDoorwayConfig(const ConfigReader& r);

class DoorwayBarrier : public Barrier {
 public:
  DoorwayBarrier(double door_x, DoorwayConfig cfg, CorridorConfig corridor);
  std::string family() const override { return "goal"; }
  double midlane() const override { return cfg_.midlane; }
  double length() const override { return cfg_.length; }
  void buildScene(double origin_y, const std::string& prefix, Scene& scene) const override;
  void begin(const Eigen::Vector2d& local) override;
  double step(const World& world, const Eigen::Vector2d& local, bool& passed) override;
  bool doorPassed() const { return door_passed_; }

 private:
  double door_x_;
  DoorwayConfig cfg_;
  CorridorConfig corridor_;
  bool door_passed_ = false;
  double prev_dist_ = 0.0;
};

class GoalFamily : public TaskFamily {
 public:
  GoalFamily(DoorwayConfig cfg, CorridorConfig corridor, int horizon, double door_lo,
             double door_hi);
  static std::unique_ptr<TaskFamily> create(const ConfigReader& cfg);
  std::string name() const override { return "goal"; }
  const ParamSpec& paramSpec() const override { return spec_; }
  int horizon() const override { return horizon_; }
  std::unique_ptr<Task> makeTask(const TaskParams& params) const override;

 private:
  DoorwayConfig cfg_;
  CorridorConfig corridor_;
  int horizon_;
  ParamSpec spec_;
};

}  // namespace mlps_sim
