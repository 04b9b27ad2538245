#include "mlps_sim/families/goal.h"

namespace mlps_sim {

DoorwayConfig readDoorwayConfig(const ConfigReader& r) {
  DoorwayConfig c;
  r.get("midlane", c.midlane, 1.0, 100.0);
  r.get("length", c.length, 2.0, 200.0);
  r.get("door_width", c.door_width, 0.5, 10.0);
  r.get("door_bonus", c.door_bonus, 0.0, 1000.0);
  r.get("goal_bonus", c.goal_bonus, 0.0, 1000.0);
  if (c.length <= c.midlane) r.fail("length", std::to_string(c.length), "must exceed midlane");
  return c;
}

DoorwayBarrier::DoorwayBarrier(double door_x, DoorwayConfig cfg, CorridorConfig corridor)
    : door_x_(door_x), cfg_(cfg), corridor_(corridor) {}

void DoorwayBarrier::buildScene(double y0, const std::string& prefix, Scene& scene) const {
  const double w = corridor_.half_width, t = corridor_.wall_thickness;
  const double y = y0 + cfg_.midlane;
  const double d0 = door_x_ - cfg_.door_width / 2, d1 = door_x_ + cfg_.door_width / 2;
  scene.add(corridor::floorBox(prefix + "floor", -w, w, y0, y0 + cfg_.length));
  if (d0 > -w) scene.add(corridor::wallBox(prefix + "wall_left", corridor_, -w, d0, y - t, y + t));
  if (d1 < w) scene.add(corridor::wallBox(prefix + "wall_right", corridor_, d1, w, y - t, y + t));
  Primitive door = corridor::marker(prefix + "door", PrimitiveKind::Door, {door_x_, y, 0.05},
                                    cfg_.door_width / 2, {0.2, 0.5, 1.0, 0.3});
  scene.add(door);
  scene.add(corridor::marker(prefix + "goal", PrimitiveKind::Goal, {0.0, y0 + cfg_.length, 0.05},
                             corridor_.goal_radius, {0.1, 0.9, 0.2, 0.4}));
}

void DoorwayBarrier::begin(const Eigen::Vector2d& local) {
  door_passed_ = false;
  prev_dist_ = (local - Eigen::Vector2d(door_x_, cfg_.midlane)).norm();
}

double DoorwayBarrier::step(const World&, const Eigen::Vector2d& local, bool& passed) {
  double r = 0.0;
  const Eigen::Vector2d goal(0.0, cfg_.length);
  if (!door_passed_) {
    double d = (local - Eigen::Vector2d(door_x_, cfg_.midlane)).norm();
    r += prev_dist_ - d;
    prev_dist_ = d;
    if (local.y() > cfg_.midlane + corridor_.wall_thickness) {
      door_passed_ = true;
      r += cfg_.door_bonus;
      prev_dist_ = (local - goal).norm();
    }
    return r;
  }
  double d = (local - goal).norm();
  r += prev_dist_ - d;
  prev_dist_ = d;
  if (d <= corridor_.goal_radius) {
    r += cfg_.goal_bonus;
    passed = true;
  }
  return r;
}

GoalFamily::GoalFamily(DoorwayConfig cfg, CorridorConfig corridor, int horizon, double lo,
                       double hi)
    : cfg_(cfg), corridor_(corridor), horizon_(horizon) {
  spec_.names = {"door_x"};
  spec_.lower = {lo};
  spec_.upper = {hi};
}

std::unique_ptr<TaskFamily> GoalFamily::create(const ConfigReader& r) {
  CorridorConfig corridor = readCorridorConfig(r.child("corridor"));
  DoorwayConfig cfg = readDoorwayConfig(r);
  int horizon = 400;
  r.get("horizon", horizon, 1, 1000000);
  std::vector<double> range{-10.0, 10.0};
  r.get("door_range", range);
  const double limit = corridor.half_width - cfg.door_width / 2;
  if (range.size() != 2 || range[0] > range[1] || range[0] < -limit || range[1] > limit) {
    r.fail("door_range",
           "[" +
               joinStrings({std::to_string(range.empty() ? 0 : range[0]),
                            std::to_string(range.size() > 1 ? range[1] : 0)}) +
               "]",
           "allowed: [lo, hi] with lo <= hi inside +-(half_width - door_width/2) = +-" +
               std::to_string(limit));
  }
  r.rejectUnknownKeys();
  return std::make_unique<GoalFamily>(cfg, corridor, horizon, range[0], range[1]);
}

std::unique_ptr<Task> GoalFamily::makeTask(const TaskParams& p) const {
  std::vector<std::unique_ptr<Barrier>> b;
  b.push_back(std::make_unique<DoorwayBarrier>(p[0], cfg_, corridor_));
  return std::make_unique<CorridorTask>(std::move(b), corridor_, CorridorReward::Dense);
}

}  // namespace mlps_sim
