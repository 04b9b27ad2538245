#include "mlps_sim/families/coffee_reach.h"

namespace mlps_sim {

CoffeeReachConfig readCoffeeReachConfig(const ConfigReader& r) {
  CoffeeReachConfig c;
  c.machine = readVec2(r, "machine", c.machine);
  if (c.machine.x() < -0.3 || c.machine.x() > 0.3 || c.machine.y() < 0.8 || c.machine.y() > 1.05) {
    r.fail("machine",
           "[" + std::to_string(c.machine.x()) + ", " + std::to_string(c.machine.y()) + "]",
           "allowed: x in [-0.3, 0.3], y in [0.8, 1.05]");
  }
  c.mug_x = readRange(r, "mug_x_range", c.mug_x, -0.3, 0.3);
  c.mug_y = readRange(r, "mug_y_range", c.mug_y, 0.45, 0.85);
  return c;
}

ReachFamily::ReachFamily(const ConfigReader& r, CoffeeReachConfig cfg)
    : CoffeeFamily("reach", r), cfg_(cfg) {}

std::unique_ptr<TaskFamily> ReachFamily::create(const ConfigReader& r) {
  auto f = std::make_unique<ReachFamily>(r, readCoffeeReachConfig(r));
  r.rejectUnknownKeys();
  return f;
}

std::unique_ptr<Task> ReachFamily::makeTask(const TaskParams&) const {
  CoffeeTaskSpec s = baseSpec();
  s.geometry.machine = cfg_.machine;
  s.mug_x = cfg_.mug_x;
  s.mug_y = cfg_.mug_y;
  s.hand_start = HandStart::Home;
  std::vector<std::unique_ptr<CoffeeSubtask>> sub;
  sub.push_back(makeCoffeeSubtask("reach", Eigen::Vector3d::Zero(), scene_));
  return std::make_unique<CoffeeTask>(std::move(s), std::move(sub));
}

}  // namespace mlps_sim
