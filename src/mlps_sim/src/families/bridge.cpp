#include "mlps_sim/families/bridge.h"

#include <cmath>

namespace mlps_sim {

BridgeConfig readBridgeConfig(const ConfigReader& r, const CorridorConfig& corridor) {
  BridgeConfig c;
  r.get("midlane", c.midlane, 1.0, 100.0);
  r.get("length", c.length, 2.0, 200.0);
  r.get("chasm_length", c.chasm_length, 0.5, 50.0);
  r.get("bridge_width", c.bridge_width, 0.2, 2 * corridor.half_width);
  r.get("bridge_x", c.bridge_x, -corridor.half_width, corridor.half_width);
  r.get("drift_scale", c.drift_scale, 0.0, 10.0);
  r.get("goal_bonus", c.goal_bonus, 0.0, 1000.0);
  if (c.midlane - c.chasm_length / 2 <= 0.0 || c.midlane + c.chasm_length / 2 >= c.length) {
    r.fail("chasm_length", std::to_string(c.chasm_length),
           "the chasm (midlane +- chasm_length/2) must lie strictly inside (0, length)");
  }
  if (std::abs(c.bridge_x) + c.bridge_width / 2 > corridor.half_width) {
    r.fail("bridge_width", std::to_string(c.bridge_width),
           "the bridge must fit inside the corridor (|bridge_x| + bridge_width/2 <= half_width)");
  }
  return c;
}

BridgeBarrier::BridgeBarrier(double wind, BridgeConfig cfg, CorridorConfig corridor)
    : wind_(wind), cfg_(cfg), corridor_(corridor) {}

void BridgeBarrier::buildScene(double y0, const std::string& prefix, Scene& scene) const {
  const double w = corridor_.half_width;
  const double c0 = y0 + cfg_.midlane - cfg_.chasm_length / 2;
  const double c1 = y0 + cfg_.midlane + cfg_.chasm_length / 2;
  const double b0 = cfg_.bridge_x - cfg_.bridge_width / 2,
               b1 = cfg_.bridge_x + cfg_.bridge_width / 2;
  scene.add(corridor::floorBox(prefix + "floor_near", -w, w, y0, c0));
  scene.add(corridor::floorBox(prefix + "floor_far", -w, w, c1, y0 + cfg_.length));
  Primitive deck = corridor::floorBox(prefix + "bridge", b0, b1, c0, c1);
  deck.kind = PrimitiveKind::Bridge;
  deck.rgba = {0.55, 0.4, 0.25, 1.0};
  scene.add(deck);
  corridor::addPit(prefix + "pit", corridor_, -w, w, c0, c1, scene);
  scene.add(corridor::marker(prefix + "goal", PrimitiveKind::Goal, {0.0, y0 + cfg_.length, 0.05},
                             corridor_.goal_radius, {0.1, 0.9, 0.2, 0.4}));
}

bool BridgeBarrier::inWind(const Eigen::Vector2d& local, double base_z) const {
  return std::abs(local.y() - cfg_.midlane) <= cfg_.chasm_length / 2 && base_z > 0.0;
}

void BridgeBarrier::begin(const Eigen::Vector2d& local) {
  prev_dist_ = (local - Eigen::Vector2d(0.0, cfg_.length)).norm();
}

void BridgeBarrier::beforeStep(World& world, const Eigen::Vector2d& local) {
  if (wind_ == 0.0 || !inWind(local, world.robot.basePosition(world.data).z())) return;
  // A drift of the base (not a force), so the wind is robot-independent: speed = wind * scale
  // over one control step.
  const double dt = world.model->opt.timestep * world.robot.frameSkip();
  world.robot.translateBase(world.model, world.data, wind_ * cfg_.drift_scale * dt, 0.0);
}

double BridgeBarrier::step(const World&, const Eigen::Vector2d& local, bool& passed) {
  const double d = (local - Eigen::Vector2d(0.0, cfg_.length)).norm();
  double r = prev_dist_ - d;
  prev_dist_ = d;
  if (d <= corridor_.goal_radius) {
    r += cfg_.goal_bonus;
    passed = true;
  }
  return r;
}

BridgeFamily::BridgeFamily(BridgeConfig cfg, CorridorConfig corridor, int horizon, double lo,
                           double hi)
    : cfg_(cfg), corridor_(corridor), horizon_(horizon) {
  spec_.names = {"wind"};
  spec_.lower = {lo};
  spec_.upper = {hi};
}

std::unique_ptr<TaskFamily> BridgeFamily::create(const ConfigReader& r) {
  CorridorConfig corridor = readCorridorConfig(r.child("corridor"));
  BridgeConfig cfg = readBridgeConfig(r, corridor);
  int horizon = 300;
  r.get("horizon", horizon, 1, 1000000);
  std::vector<double> range{-3.0, 3.0};
  corridor::readRange(r, "wind_range", range, -20.0, 20.0);
  r.rejectUnknownKeys();
  return std::make_unique<BridgeFamily>(cfg, corridor, horizon, range[0], range[1]);
}

std::unique_ptr<Task> BridgeFamily::makeTask(const TaskParams& p) const {
  std::vector<std::unique_ptr<Barrier>> b;
  b.push_back(std::make_unique<BridgeBarrier>(p[0], cfg_, corridor_));
  return std::make_unique<CorridorTask>(std::move(b), corridor_, CorridorReward::Dense);
}

}  // namespace mlps_sim
