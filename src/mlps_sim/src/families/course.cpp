#include "mlps_sim/families/course.h"

#include <algorithm>

namespace mlps_sim {

const std::vector<std::string>& CourseFamily::barrierFamilies() {
  static const std::vector<std::string> names{"goal", "bridge", "gather", "gather_one_coin", "box"};
  return names;
}

CourseFamily::CourseFamily(std::string name,
                           std::map<std::string, std::unique_ptr<TaskFamily>> families,
                           std::vector<CourseBarrierSpec> barriers, CorridorConfig corridor,
                           CorridorReward mode, CourseRewards rewards, int horizon)
    : name_(std::move(name)),
      families_(std::move(families)),
      barriers_(std::move(barriers)),
      corridor_(corridor),
      mode_(mode),
      rewards_(rewards),
      horizon_(horizon) {
  for (const auto& b : barriers_) {
    if (!families_.count(b.family)) {
      throw std::invalid_argument("course barrier of unconfigured family '" + b.family + "'");
    }
    families_.at(b.family)->validate(b.params);
  }
}

std::unique_ptr<TaskFamily> CourseFamily::makeSubFamily(const ConfigReader& r,
                                                        const std::string& name) {
  const auto& valid = barrierFamilies();
  if (std::find(valid.begin(), valid.end(), name) == valid.end()) {
    r.fail("families", name, "valid barrier families: " + joinStrings(valid));
  }
  ConfigReader section = r.child(name);
  if (section.has("corridor")) {
    section.fail("corridor", "<map>", "set the corridor once, at the course level");
  }
  YAML::Node sub = YAML::Clone(section.node());
  r.child("corridor");  // mark it read even when absent
  if (r.has("corridor")) sub["corridor"] = YAML::Clone(r.node()["corridor"]);
  return taskFamilyRegistry().create(name, ConfigReader(sub, section.path()));
}

void CourseFamily::readRewards(const ConfigReader& r, CorridorReward& mode, CourseRewards& rw) {
  std::string reward = "sparse";
  r.getChoice("reward", reward, {"sparse", "dense"});
  mode = reward == "sparse" ? CorridorReward::Sparse : CorridorReward::DenseAndSparse;
  r.get("per_barrier_reward", rw.per_barrier, 0.0, 1e6);
  r.get("final_reward", rw.final_goal, 0.0, 1e6);
}

std::unique_ptr<TaskFamily> CourseFamily::create(const ConfigReader& r) {
  CorridorConfig corridor = readCorridorConfig(r.child("corridor"));
  std::vector<std::string> names{"goal", "bridge", "gather"};
  r.get("families", names);
  if (names.empty()) r.fail("families", "[]", "list at least one barrier family");
  std::map<std::string, std::unique_ptr<TaskFamily>> families;
  for (const auto& n : names) {
    if (families.count(n)) r.fail("families", n, "list each family once");
    families[n] = makeSubFamily(r, n);
  }
  int n = 10;
  r.get("n_barriers", n, 1, 1000);
  unsigned long seed = 0;
  r.get("seed", seed);
  // An explicit order overrides the seeded draw (the hidden parameters still come from the seed).
  std::vector<std::string> order;
  r.get("order", order);
  for (const auto& o : order) {
    if (!families.count(o))
      r.fail("order", o, "each entry must be one of families: " + joinStrings(names));
  }
  if (!order.empty() && r.has("n_barriers") && static_cast<int>(order.size()) != n) {
    r.fail("n_barriers", std::to_string(n),
           "must equal the length of order (" + std::to_string(order.size()) + ")");
  }
  // Own draws rather than std:: distributions for the order, so that it is easy to reproduce.
  Rng rng(seed);
  if (order.empty()) {
    // Every family at least once when there is room, the rest uniform, then shuffled.
    for (int i = 0; i < n; ++i) {
      order.push_back(i < static_cast<int>(names.size()) ? names[i] : names[rng() % names.size()]);
    }
    for (int i = n - 1; i > 0; --i) std::swap(order[i], order[rng() % (i + 1)]);
  }
  std::vector<CourseBarrierSpec> barriers;
  for (const auto& o : order) barriers.push_back({o, families.at(o)->sample(rng)});

  CorridorReward mode;
  CourseRewards rewards;
  readRewards(r, mode, rewards);
  int steps_per_barrier = 400;
  r.get("steps_per_barrier", steps_per_barrier, 1, 100000);
  int horizon = steps_per_barrier * static_cast<int>(barriers.size());
  r.get("horizon", horizon, 1, 100000000);
  r.rejectUnknownKeys();
  return std::make_unique<CourseFamily>("course", std::move(families), std::move(barriers),
                                        corridor, mode, rewards, horizon);
}

std::unique_ptr<Task> CourseFamily::makeTask(const TaskParams&) const {
  std::vector<std::unique_ptr<Barrier>> all;
  for (const auto& spec : barriers_) {
    auto task = families_.at(spec.family)->makeTask(spec.params);
    auto* corridor_task = dynamic_cast<CorridorTask*>(task.get());
    if (!corridor_task) {
      throw std::logic_error("family '" + spec.family + "' does not make corridor tasks");
    }
    for (auto& b : corridor_task->releaseBarriers()) all.push_back(std::move(b));
  }
  return std::make_unique<CorridorTask>(std::move(all), corridor_, mode_, rewards_);
}

}  // namespace mlps_sim
