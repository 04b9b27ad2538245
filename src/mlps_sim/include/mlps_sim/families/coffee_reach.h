// reach: move the hand to the mug (within hand_success). A discrete skill: no hidden
// parameter; the mug starts anywhere between push's start range and the spout (per-episode
// noise), so the skill works wherever make_coffee has left the mug. The hand starts at home.
#pragma once

#include "mlps_sim/families/coffee_task.h"

namespace mlps_sim {

struct CoffeeReachConfig {
  Eigen::Vector2d machine{0.0, 0.945};
  Eigen::Vector2d mug_x{-0.1, 0.1}, mug_y{0.55, 0.75};
};
CoffeeReachConfig readCoffeeReachConfig(const ConfigReader& r);

class ReachFamily : public CoffeeFamily {
 public:
  ReachFamily(const ConfigReader& r, CoffeeReachConfig cfg);
  static std::unique_ptr<TaskFamily> create(const ConfigReader& r);
  std::unique_ptr<Task> makeTask(const TaskParams& params) const override;

 private:
  CoffeeReachConfig cfg_;
};

}  // namespace mlps_sim
