#include "mlps_sim/families/coffee_pull.h"

namespace mlps_sim {

CoffeePullFamily::CoffeePullFamily(const ConfigReader& r, CoffeePullConfig cfg)
    : CoffeeFamily("coffee_pull", r), cfg_(cfg) {
  spec_.names = {"goal_x", "goal_y", "spout_x", "spout_y"};
  spec_.lower = {cfg_.goal_x[0], cfg_.goal_y[0], cfg_.spout_x[0], cfg_.spout_y[0]};
  spec_.upper = {cfg_.goal_x[1], cfg_.goal_y[1], cfg_.spout_x[1], cfg_.spout_y[1]};
}

std::unique_ptr<TaskFamily> CoffeePullFamily::create(const ConfigReader& r) {
  CoffeePullConfig c;
  c.goal_x = readRange(r, "goal_x_range", c.goal_x, -0.3, 0.3);
  c.goal_y = readRange(r, "goal_y_range", c.goal_y, 0.45, 0.7);
  // The machine (spout + 0.22 in y) stays on the table: y <= 1.05.
  c.spout_x = readRange(r, "spout_x_range", c.spout_x, -0.3, 0.3);
  c.spout_y = readRange(r, "spout_y_range", c.spout_y, 0.6, 0.83);
  r.get("mug_noise", c.mug_noise, 0.0, 0.07);
  r.get("min_separation", c.min_separation, 0.0, 0.3);
  r.get("observe_goal", c.observe_goal);
  c.hold_mug = readHoldMugStart(r);
  c.near_mug = readNearMugStart(r);
  auto f = std::make_unique<CoffeePullFamily>(r, c);
  r.rejectUnknownKeys();
  return f;
}

std::unique_ptr<Task> CoffeePullFamily::makeTask(const TaskParams& p) const {
  CoffeeTaskSpec s = baseSpec();
  const Eigen::Vector3d goal(p[0], p[1], scene_.mug_half_height);
  const Eigen::Vector2d spout(p[2], p[3]);
  s.geometry.machine = Eigen::Vector2d(spout.x(), spout.y() - scene_.spout_offset_y);
  s.geometry.goals = {goal};
  s.mug_x = {spout.x() - cfg_.mug_noise, spout.x() + cfg_.mug_noise};
  s.mug_y = {spout.y() - cfg_.mug_noise, spout.y() + cfg_.mug_noise};
  s.keep_away = Eigen::Vector2d(p[0], p[1]);
  s.min_separation = cfg_.min_separation;
  s.hand_start = HandStart::AboveMug;
  s.hold_mug = cfg_.hold_mug;
  s.near_mug = cfg_.near_mug;
  s.observe_goal = cfg_.observe_goal;
  std::vector<std::unique_ptr<CoffeeSubtask>> sub;
  sub.push_back(makeCoffeeSubtask("pull", goal, scene_));
  return std::make_unique<CoffeeTask>(std::move(s), std::move(sub));
}

}  // namespace mlps_sim
