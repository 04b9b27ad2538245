// coffee_pull (MetaWorld coffee-pull-v2, hand starting above the mug): pull the mug from under
// the machine to a goal in front of it. Task parameters: the goal (x, y) and the spout (x, y),
// under which the mug starts with per-episode noise: in make_coffee and coffee_smooth the pull
// starts wherever a push left the mug, so the spout ranges over push's goal range. The scene is
// compiled per task, so the machine follows the spout per task, not per episode.
#pragma once

#include "mlps_sim/families/coffee_task.h"

namespace mlps_sim {

struct CoffeePullConfig {
  Eigen::Vector2d goal_x{-0.1, 0.1}, goal_y{0.55, 0.65};
  // Where the mug starts: under the machine's spout, wherever a push left it (push's goal range;
  // the machine stands at spout - spout_offset_y). Part of the task, like the goal.
  Eigen::Vector2d spout_x{-0.1, 0.1}, spout_y{0.70, 0.79};
  double mug_noise = 0.05;      // uniform +- on the mug start around the spout (a push succeeds
                                // within mug_success 0.07 of its goal)
  double min_separation = 0.1;  // mug start at least this far from the goal (x, y)
  bool observe_goal = false;
  // Chained starts (CoffeeTaskSpec): the mug held, as a push leaves it (coffee_smooth), or the
  // hand just above it, as a reach leaves it (make_coffee). Independent draws; a held mug wins.
  HoldMugStart hold_mug;
  NearMugStart near_mug;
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
