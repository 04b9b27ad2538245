#include "mlps_sim/families/coffee_smooth.h"

namespace mlps_sim {

CoffeeSmoothFamily::CoffeeSmoothFamily(const ConfigReader& r, CoffeeSmoothConfig cfg)
    : CoffeeFamily("coffee_smooth", r, 6000, false), cfg_(cfg) {}

std::unique_ptr<TaskFamily> CoffeeSmoothFamily::create(const ConfigReader& r) {
  CoffeeSmoothConfig c;
  r.get("n_targets", c.n_targets, 2, 100);
  c.start = readVec2(r, "start", c.start);
  c.end = readVec2(r, "end", c.end);
  r.get("push_offset_y", c.push_offset_y, 0.08, 0.3);
  for (const auto* key : {"start", "end"}) {
    const Eigen::Vector2d& p = std::string(key) == "start" ? c.start : c.end;
    if (std::abs(p.x()) > 0.4 || p.y() < 0.45 || p.y() + c.push_offset_y > 0.9) {
      r.fail(
          key, "[" + std::to_string(p.x()) + ", " + std::to_string(p.y()) + "]",
          "allowed: |x| <= 0.4, y >= 0.45 and y + push_offset_y <= 0.9 (on the table, in reach)");
    }
  }
  c.reward = readCoffeeReward(r, c.reward);
  r.get("per_subtask_reward", c.per_subtask, 0.0, 1e6);
  r.get("final_reward", c.final_reward, 0.0, 1e6);
  auto f = std::make_unique<CoffeeSmoothFamily>(r, c);
  r.rejectUnknownKeys();
  return f;
}

Eigen::Vector3d CoffeeSmoothFamily::target(int i) const {
  const double t = static_cast<double>(i) / (cfg_.n_targets - 1);
  Eigen::Vector2d p = cfg_.start + t * (cfg_.end - cfg_.start);
  if (i % 2 == 0) p.y() += cfg_.push_offset_y;
  return {p.x(), p.y(), scene_.mug_half_height};
}

std::unique_ptr<Task> CoffeeSmoothFamily::makeTask(const TaskParams&) const {
  CoffeeTaskSpec s = baseSpec();
  s.mug_x = {cfg_.start.x(), cfg_.start.x()};
  s.mug_y = {cfg_.start.y(), cfg_.start.y()};
  s.hand_start = HandStart::AboveMug;
  s.subtask_labels = {"push", "pull"};
  s.observe_progress = true;
  s.reward = cfg_.reward == CoffeeReward::Dense ? CoffeeReward::DenseAndSparse : cfg_.reward;
  s.subtask_bonus = cfg_.per_subtask;
  s.final_bonus = cfg_.final_reward;
  std::vector<std::unique_ptr<CoffeeSubtask>> sub;
  for (int i = 0; i < cfg_.n_targets; ++i) {
    s.geometry.goals.push_back(target(i));
    sub.push_back(makeCoffeeSubtask(i % 2 == 0 ? "push" : "pull", target(i), scene_));
  }
  return std::make_unique<CoffeeTask>(std::move(s), std::move(sub));
}

}  // namespace mlps_sim
