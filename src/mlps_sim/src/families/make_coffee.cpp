#include "mlps_sim/families/make_coffee.h"

#include <algorithm>
#include <sstream>

namespace mlps_sim {

const std::vector<std::string>& MakeCoffeeFamily::subtaskLabels() {
  static const std::vector<std::string> labels{"push", "button", "return", "reach", "pull"};
  return labels;
}

MakeCoffeeFamily::MakeCoffeeFamily(const ConfigReader& r, MakeCoffeeSetup setup,
                                   CoffeeReward reward, double per_subtask, double final_reward)
    : CoffeeFamily("make_coffee", r, 2500, false),
      setup_(std::move(setup)),
      reward_(reward),
      per_subtask_(per_subtask),
      final_(final_reward) {}

namespace {
// The physical constraints of a shuffled order: the mug is under the machine before the
// button is pressed, and coffee is made before the mug is pulled out.
bool validOrder(const std::vector<std::string>& o) {
  auto at = [&](const char* k) { return std::find(o.begin(), o.end(), k) - o.begin(); };
  return at("push") < at("button") && at("button") < at("pull");
}
}  // namespace

std::unique_ptr<TaskFamily> MakeCoffeeFamily::create(const ConfigReader& r) {
  // Ranges of the single families (ENVIRONMENTS.md), from which the seed draws.
  const Eigen::Vector2d mug_x = readRange(r, "mug_x_range", {-0.1, 0.1}, -0.3, 0.3);
  const Eigen::Vector2d mug_y = readRange(r, "mug_y_range", {0.55, 0.65}, 0.45, 0.85);
  const Eigen::Vector2d push_x = readRange(r, "push_goal_x_range", {-0.05, 0.05}, -0.3, 0.3);
  const Eigen::Vector2d push_y = readRange(r, "push_goal_y_range", {0.70, 0.75}, 0.5, 0.8);
  const Eigen::Vector2d pull_x = readRange(r, "pull_goal_x_range", {-0.1, 0.1}, -0.3, 0.3);
  const Eigen::Vector2d pull_y = readRange(r, "pull_goal_y_range", {0.55, 0.65}, 0.45, 0.7);
  double min_sep = 0.15;
  r.get("min_separation", min_sep, 0.0, 0.3);
  unsigned long seed = 0;
  r.get("seed", seed);
  MakeCoffeeSetup s;
  s.order = {"push", "button", "return", "reach", "pull"};
  r.get("order", s.order);
  bool shuffle = false;
  r.get("shuffle_order", shuffle);
  r.get("button_needs_mug", s.button_needs_mug);
  {
    std::vector<std::string> sorted = s.order, want = subtaskLabels();
    std::sort(sorted.begin(), sorted.end());
    std::sort(want.begin(), want.end());
    if (sorted != want || !validOrder(s.order)) {
      r.fail("order", "[" + joinStrings(s.order) + "]",
             "allowed: each of push, button, return, reach, pull once, push before button "
             "before pull");
    }
  }
  const CoffeeReward reward = readCoffeeReward(r, CoffeeReward::Sparse);
  double per_subtask = 5.0, final_reward = 100.0;
  r.get("per_subtask_reward", per_subtask, 0.0, 1e6);
  r.get("final_reward", final_reward, 0.0, 1e6);

  Rng rng(seed);
  auto draw = [&](const Eigen::Vector2d& x, const Eigen::Vector2d& y) {
    return Eigen::Vector2d(std::uniform_real_distribution<double>(x[0], x[1])(rng),
                           std::uniform_real_distribution<double>(y[0], y[1])(rng));
  };
  s.push_goal = draw(push_x, push_y);
  for (int i = 0; i < 1000; ++i) {
    s.mug_start = draw(mug_x, mug_y);
    if ((s.mug_start - s.push_goal).norm() >= min_sep) break;
  }
  s.pull_goal = draw(pull_x, pull_y);
  // Explicit values override the seeded draws (to reproduce one scene), inside the same ranges.
  auto override = [&](const char* key, Eigen::Vector2d& v, const Eigen::Vector2d& x,
                      const Eigen::Vector2d& y) {
    if (!r.has(key)) {
      r.get(key, v.x(), 0.0, 0.0);  // marks the key as known (absent: no effect)
      return;
    }
    v = readVec2(r, key, v);
    if (v.x() < x[0] || v.x() > x[1] || v.y() < y[0] || v.y() > y[1]) {
      std::ostringstream val, allowed;
      val << "[" << v.x() << ", " << v.y() << "]";
      allowed << "allowed: x in [" << x[0] << ", " << x[1] << "], y in [" << y[0] << ", " << y[1]
              << "]";
      r.fail(key, val.str(), allowed.str());
    }
  };
  override("push_goal", s.push_goal, push_x, push_y);
  override("mug_start", s.mug_start, mug_x, mug_y);
  override("pull_goal", s.pull_goal, pull_x, pull_y);
  if (shuffle) {
    do {
      std::shuffle(s.order.begin(), s.order.end(), rng);
    } while (!validOrder(s.order));
  }
  auto f = std::make_unique<MakeCoffeeFamily>(r, s, reward, per_subtask, final_reward);
  f->setup_.machine = {s.push_goal.x(), s.push_goal.y() - f->scene().spout_offset_y};
  r.rejectUnknownKeys();
  return f;
}

std::unique_ptr<Task> MakeCoffeeFamily::makeTask(const TaskParams&) const {
  CoffeeTaskSpec s = baseSpec();
  const double z = scene_.mug_half_height;
  const Eigen::Vector3d push(setup_.push_goal.x(), setup_.push_goal.y(), z);
  const Eigen::Vector3d pull(setup_.pull_goal.x(), setup_.pull_goal.y(), z);
  s.geometry.machine = setup_.machine;
  s.geometry.goals = {push, pull};
  s.mug_x = {setup_.mug_start.x(), setup_.mug_start.x()};
  s.mug_y = {setup_.mug_start.y(), setup_.mug_start.y()};
  // The push and pull skills were trained starting above the mug.
  const std::string& first = setup_.order.front();
  s.hand_start = first == "push" || first == "pull" ? HandStart::AboveMug : HandStart::Home;
  s.observe_button = true;
  s.subtask_labels = subtaskLabels();
  s.observe_progress = true;
  s.reward = reward_ == CoffeeReward::Dense ? CoffeeReward::DenseAndSparse : reward_;
  s.subtask_bonus = per_subtask_;
  s.final_bonus = final_;
  std::vector<std::unique_ptr<CoffeeSubtask>> sub;
  for (const auto& k : setup_.order) {
    if (k == "button" && setup_.button_needs_mug)
      sub.push_back(std::make_unique<PressButton>(scene_, push));
    else
      sub.push_back(makeCoffeeSubtask(k, k == "pull" ? pull : push, scene_));
  }
  return std::make_unique<CoffeeTask>(std::move(s), std::move(sub));
}

}  // namespace mlps_sim
