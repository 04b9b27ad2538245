#include "mlps_sim/families/coffee_return.h"

namespace mlps_sim {

ReturnFamily::ReturnFamily(const ConfigReader& r, CoffeeReturnConfig cfg)
    : CoffeeFamily("return", r), cfg_(cfg) {}

std::unique_ptr<TaskFamily> ReturnFamily::create(const ConfigReader& r) {
  CoffeeReturnConfig c;
  c.where = readCoffeeReachConfig(r);
  const Eigen::Vector2d x =
      readRange(r, "hand_x_range", {c.hand_low.x(), c.hand_high.x()}, -0.5, 0.5);
  const Eigen::Vector2d y =
      readRange(r, "hand_y_range", {c.hand_low.y(), c.hand_high.y()}, 0.35, 1.0);
  const Eigen::Vector2d z =
      readRange(r, "hand_z_range", {c.hand_low.z(), c.hand_high.z()}, 0.02, 0.5);
  c.hand_low = {x[0], y[0], z[0]};
  c.hand_high = {x[1], y[1], z[1]};
  c.hold_mug = readHoldMugStart(r);
  auto f = std::make_unique<ReturnFamily>(r, c);
  r.rejectUnknownKeys();
  return f;
}

std::unique_ptr<Task> ReturnFamily::makeTask(const TaskParams&) const {
  CoffeeTaskSpec s = baseSpec();
  s.geometry.machine = cfg_.where.machine;
  s.mug_x = cfg_.where.mug_x;
  s.mug_y = cfg_.where.mug_y;
  s.hand_start = HandStart::RandomBox;
  s.hand_low = cfg_.hand_low;
  s.hand_high = cfg_.hand_high;
  s.hold_mug = cfg_.hold_mug;
  std::vector<std::unique_ptr<CoffeeSubtask>> sub;
  sub.push_back(makeCoffeeSubtask("return", Eigen::Vector3d::Zero(), scene_));
  return std::make_unique<CoffeeTask>(std::move(s), std::move(sub));
}

}  // namespace mlps_sim
