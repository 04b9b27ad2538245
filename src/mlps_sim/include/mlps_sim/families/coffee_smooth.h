// coffee_smooth: push and pull the mug, alternately, to n_targets targets whose x moves
// smoothly across the table (paper App.: 12 targets from [0.9, 0.57, 0] to [-0.9, 0.64, 0]).
// Scaled to our table: the pull targets lie on the line from `start` to `end`; each push target
// is the same point moved push_offset_y toward the back. Subtask i (from 0) is a push when i is
// even. No machine (it would stand in the way of targets across the table). The targets are
// fixed by the config, so the family has no hidden parameter (ParamSpec dim 0). Rewards as
// make_coffee; `subtask` is a one-hot over (push, pull).
#pragma once

#include "mlps_sim/families/coffee_task.h"

namespace mlps_sim {

struct CoffeeSmoothConfig {
  int n_targets = 12;
  Eigen::Vector2d start{0.1, 0.57}, end{-0.1, 0.64};
  double push_offset_y = 0.15;  // more than mug_success, so no target is reached for free
  CoffeeReward reward = CoffeeReward::Sparse;
  double per_subtask = 5.0, final_reward = 100.0;
};

class CoffeeSmoothFamily : public CoffeeFamily {
 public:
  CoffeeSmoothFamily(const ConfigReader& r, CoffeeSmoothConfig cfg);
  static std::unique_ptr<TaskFamily> create(const ConfigReader& r);
  std::unique_ptr<Task> makeTask(const TaskParams& params) const override;
  // Target i (mug centre), push targets at even i.
  Eigen::Vector3d target(int i) const;
  const CoffeeSmoothConfig& config() const { return cfg_; }

 private:
  CoffeeSmoothConfig cfg_;
};

}  // namespace mlps_sim
