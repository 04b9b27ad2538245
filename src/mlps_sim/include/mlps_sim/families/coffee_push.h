// coffee_push (MetaWorld coffee-push-v2, hand starting above the mug): push the mug to a goal
// under the machine. Hidden parameter: the goal (x, y); machine = goal + (0, 0.22).
#pragma once

#include "mlps_sim/families/coffee_task.h"

namespace mlps_sim {

struct CoffeePushConfig {
  // Cover make_coffee's and coffee_smooth's push goals and mug starts
  // (config/families/coffee_push.yaml).
  Eigen::Vector2d goal_x{-0.1, 0.1}, goal_y{0.70, 0.79};
  Eigen::Vector2d mug_x{-0.17, 0.17}, mug_y{0.50, 0.71};
  double min_separation = 0.15;  // mug start at least this far from the goal (x, y)
  bool observe_goal = false;     // true: a fully observed (multi-task) variant with `goal`
};

class CoffeePushFamily : public CoffeeFamily {
 public:
  CoffeePushFamily(const ConfigReader& r, CoffeePushConfig cfg);
  static std::unique_ptr<TaskFamily> create(const ConfigReader& r);
  std::unique_ptr<Task> makeTask(const TaskParams& params) const override;
  const CoffeePushConfig& config() const { return cfg_; }

 private:
  CoffeePushConfig cfg_;
};

}  // namespace mlps_sim
