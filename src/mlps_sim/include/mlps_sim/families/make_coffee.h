// make_coffee: push the mug under the machine, press the button, return, reach the mug, pull it
// to the target (paper, Sec. 4). The config seed fixes the hidden parameters (mug start, push
// goal = spout, hence machine and button, pull target) and, with shuffle_order, the subtask
// order, so the family has no hidden parameter of its own (ParamSpec dim 0). Sparse reward:
// +per_subtask_reward per completed subtask, +final_reward at the end; `reward: dense` adds the
// current subtask's MetaWorld reward (for flat baselines). The observation carries `subtask`,
// a one-hot over (push, button, return, reach, pull), and `subtasks_done`. Explicit push_goal,
// mug_start, pull_goal keys override the seeded draws (to reproduce one scene).
#pragma once

#include "mlps_sim/families/coffee_task.h"

namespace mlps_sim {

struct MakeCoffeeSetup {
  std::vector<std::string> order;  // subtask kinds
  Eigen::Vector2d mug_start, push_goal, machine, pull_goal;
  // The button counts only with the mug under the spout (within mug_success of the push goal).
  bool button_needs_mug = true;
};

class MakeCoffeeFamily : public CoffeeFamily {
 public:
  // The labels of the `subtask` one-hot, in this order.
  static const std::vector<std::string>& subtaskLabels();

  MakeCoffeeFamily(const ConfigReader& r, MakeCoffeeSetup setup, CoffeeReward reward,
                   double per_subtask, double final_reward);
  static std::unique_ptr<TaskFamily> create(const ConfigReader& r);
  std::unique_ptr<Task> makeTask(const TaskParams& params) const override;
  const MakeCoffeeSetup& setup() const { return setup_; }

 private:
  MakeCoffeeSetup setup_;
  CoffeeReward reward_;
  double per_subtask_, final_;
};

}  // namespace mlps_sim
