// return: move the hand back to hand_home (within hand_success). A discrete skill: no hidden
// parameter; the hand starts anywhere in a box in front of the machine (where the other coffee
// skills end), the mug anywhere in reach's range.
#pragma once

#include "mlps_sim/families/coffee_reach.h"

namespace mlps_sim {

struct CoffeeReturnConfig {
  CoffeeReachConfig where;  // machine and mug ranges, as for reach
  Eigen::Vector3d hand_low{-0.1, 0.45, 0.12}, hand_high{0.1, 0.65, 0.3};  // clear of the mug
  HoldMugStart hold_mug;  // CoffeeTaskSpec::hold_mug
};

class ReturnFamily : public CoffeeFamily {
 public:
  ReturnFamily(const ConfigReader& r, CoffeeReturnConfig cfg);
  static std::unique_ptr<TaskFamily> create(const ConfigReader& r);
  std::unique_ptr<Task> makeTask(const TaskParams& params) const override;

 private:
  CoffeeReturnConfig cfg_;
};

}  // namespace mlps_sim
