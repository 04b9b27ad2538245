#include "mlps_sim/families/coffee_push.h"

namespace mlps_sim {

CoffeePushFamily::CoffeePushFamily(const ConfigReader& r, CoffeePushConfig cfg)
    : CoffeeFamily("coffee_push", r), cfg_(cfg) {
  spec_.names = {"goal_x", "goal_y"};
  spec_.lower = {cfg_.goal_x[0], cfg_.goal_y[0]};
  spec_.upper = {cfg_.goal_x[1], cfg_.goal_y[1]};
}

std::unique_ptr<TaskFamily> CoffeePushFamily::create(const ConfigReader& r) {
  CoffeePushConfig c;
  c.goal_x = readRange(r, "goal_x_range", c.goal_x, -0.3, 0.3);
  c.goal_y = readRange(r, "goal_y_range", c.goal_y, 0.5, 0.85);
  c.mug_x = readRange(r, "mug_x_range", c.mug_x, -0.3, 0.3);
  c.mug_y = readRange(r, "mug_y_range", c.mug_y, 0.45, 0.85);
  r.get("min_separation", c.min_separation, 0.0, 0.3);
  r.get("observe_goal", c.observe_goal);
  auto f = std::make_unique<CoffeePushFamily>(r, c);
  r.rejectUnknownKeys();
  return f;
}

std::unique_ptr<Task> CoffeePushFamily::makeTask(const TaskParams& p) const {
  CoffeeTaskSpec s = baseSpec();
  const Eigen::Vector3d goal(p[0], p[1], scene_.mug_half_height);
  s.geometry.machine = Eigen::Vector2d(p[0], p[1] - scene_.spout_offset_y);
  s.geometry.goals = {goal};
  s.mug_x = cfg_.mug_x;
  s.mug_y = cfg_.mug_y;
  s.keep_away = Eigen::Vector2d(p[0], p[1]);
  s.min_separation = cfg_.min_separation;
  s.hand_start = HandStart::AboveMug;
  s.observe_goal = cfg_.observe_goal;
  std::vector<std::unique_ptr<CoffeeSubtask>> sub;
  sub.push_back(makeCoffeeSubtask("push", goal, scene_));
  return std::make_unique<CoffeeTask>(std::move(s), std::move(sub));
}

}  // namespace mlps_sim
