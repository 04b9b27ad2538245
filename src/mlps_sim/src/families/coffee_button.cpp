#include "mlps_sim/families/coffee_button.h"

namespace mlps_sim {

CoffeeButtonFamily::CoffeeButtonFamily(const ConfigReader& r, CoffeeButtonConfig cfg)
    : CoffeeFamily("coffee_button", r), cfg_(cfg) {
  spec_.names = {"button_x", "button_y"};
  spec_.lower = {cfg_.button_x[0], cfg_.button_y[0]};
  spec_.upper = {cfg_.button_x[1], cfg_.button_y[1]};
}

std::unique_ptr<TaskFamily> CoffeeButtonFamily::create(const ConfigReader& r) {
  CoffeeButtonConfig c;
  c.button_x = readRange(r, "button_x_range", c.button_x, -0.3, 0.3);
  // The hand must fit in front of the button: its y stays above the workspace's 0.35 + 0.1.
  c.button_y = readRange(r, "button_y_range", c.button_y, 0.5, 0.8);
  c.hold_mug = readHoldMugStart(r);
  auto f = std::make_unique<CoffeeButtonFamily>(r, c);
  r.rejectUnknownKeys();
  return f;
}

std::unique_ptr<Task> CoffeeButtonFamily::makeTask(const TaskParams& p) const {
  CoffeeTaskSpec s = baseSpec();
  s.geometry.machine = Eigen::Vector2d(p[0], p[1] - scene_.spout_offset_y);
  s.mug_x = {p[0], p[0]};
  s.mug_y = {p[1], p[1]};
  s.hand_start = HandStart::Home;
  s.hold_mug = cfg_.hold_mug;
  s.observe_button = true;
  std::vector<std::unique_ptr<CoffeeSubtask>> sub;
  sub.push_back(makeCoffeeSubtask("button", Eigen::Vector3d::Zero(), scene_));
  return std::make_unique<CoffeeTask>(std::move(s), std::move(sub));
}

}  // namespace mlps_sim
