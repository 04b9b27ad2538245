// coffee_button (MetaWorld coffee-button-v2): press the machine's button by at least
// press_threshold. Hidden parameter: the button position (x, y); machine = button + (0, 0.22),
// the mug stands under the spout, the hand starts at hand_home.
#pragma once

#include "mlps_sim/families/coffee_task.h"

namespace mlps_sim {

struct CoffeeButtonConfig {
  // MetaWorld's machine range x in [-0.1, 0.1], y in [0.8, 0.9], moved to the button (-0.22),
  // widened in y to cover make_coffee's buttons (at its push goal, y in [0.70, 0.75]).
  Eigen::Vector2d button_x{-0.1, 0.1}, button_y{0.58, 0.76};
  HoldMugStart hold_mug;  // CoffeeTaskSpec::hold_mug
};

class CoffeeButtonFamily : public CoffeeFamily {
 public:
  CoffeeButtonFamily(const ConfigReader& r, CoffeeButtonConfig cfg);
  static std::unique_ptr<TaskFamily> create(const ConfigReader& r);
  std::unique_ptr<Task> makeTask(const TaskParams& params) const override;

 private:
  CoffeeButtonConfig cfg_;
};

}  // namespace mlps_sim
