// coffee_pull (MetaWorld coffee-pull-v2, hand starting above the mug): pull the mug from under
// the machine to a goal in front of it. Hidden parameter: the goal (x, y). The machine stands
// at a fixed place (the scene is compiled per task, so it cannot follow a per-episode mug
// start); the mug starts under its spout with a little per-episode noise.
#pragma once

#include "mlps_sim/families/coffee_task.h"

namespace mlps_sim {

struct CoffeePullConfig {
  Eigen::Vector2d goal_x{-0.1, 0.1}, goal_y{0.55, 0.65};
  Eigen::Vector2d machine{0.0, 0.945};  // spout at (0, 0.725): the centre of push's goal range
  double mug_noise = 0.01;              // uniform +- on the mug start around the spout
  bool observe_goal = false;
};

class CoffeePullFamily : public CoffeeFamily {
 public:
  CoffeePullFamily(const ConfigReader& r, CoffeePullConfig cfg);
  static std::unique_ptr<TaskFamily> create(const ConfigReader& r);
  std::unique_ptr<Task> makeTask(const TaskParams& params) const override;
  const CoffeePullConfig& config() const { return cfg_; }

 private:
  CoffeePullConfig cfg_;
};

}  // namespace mlps_sim
