#include "mlps_sim/families/gather.h"

namespace mlps_sim {

GatherConfig readGatherConfig(const ConfigReader& r) {
  GatherConfig c;
  r.get("midlane", c.midlane, 1.0, 100.0);
  r.get("length", c.length, 2.0, 200.0);
  r.get("coin1_y", c.coin1_y, 0.0, 200.0);
  r.get("coin2_y", c.coin2_y, 0.0, 200.0);
  r.get("coin_radius", c.coin_radius, 0.05, 10.0);
  r.get("coin_bonus", c.coin_bonus, 0.0, 1000.0);
  r.get("goal_bonus", c.goal_bonus, 0.0, 1000.0);
  if (c.coin2_y >= c.length) r.fail("coin2_y", std::to_string(c.coin2_y), "must be below length");
  return c;
}

GatherBarrier::GatherBarrier(std::string family, double x1, double x2, GatherConfig cfg,
                             CorridorConfig corridor)
    : family_(std::move(family)),
      coin1_(x1, cfg.coin1_y),
      coin2_(x2, cfg.coin2_y),
      cfg_(cfg),
      corridor_(corridor) {}

void GatherBarrier::buildScene(double y0, const std::string& prefix, Scene& scene) const {
  const double w = corridor_.half_width;
  scene.add(corridor::floorBox(prefix + "floor", -w, w, y0, y0 + cfg_.length));
  const Eigen::Vector4d gold{1.0, 0.8, 0.1, 0.9};
  scene.add(corridor::marker(prefix + "coin1", PrimitiveKind::Coin,
                             {coin1_.x(), y0 + coin1_.y(), 0.5}, 0.4, gold));
  scene.add(corridor::marker(prefix + "coin2", PrimitiveKind::Coin,
                             {coin2_.x(), y0 + coin2_.y(), 0.5}, 0.4, gold));
  scene.add(corridor::marker(prefix + "goal", PrimitiveKind::Goal, {0.0, y0 + cfg_.length, 0.05},
                             corridor_.goal_radius, {0.1, 0.9, 0.2, 0.4}));
}

Eigen::Vector2d GatherBarrier::target() const {
  if (coins_ == 0) return coin1_;
  if (coins_ == 1) return coin2_;
  return {0.0, cfg_.length};
}

void GatherBarrier::begin(const Eigen::Vector2d& local) {
  coins_ = 0;
  prev_dist_ = (local - target()).norm();
}

double GatherBarrier::step(const World&, const Eigen::Vector2d& local, bool& passed) {
  const double d = (local - target()).norm();
  double r = prev_dist_ - d;
  prev_dist_ = d;
  if (coins_ < 2) {
    if (d <= cfg_.coin_radius) {
      ++coins_;
      r += cfg_.coin_bonus;
      prev_dist_ = (local - target()).norm();
    }
  } else if (d <= corridor_.goal_radius) {
    r += cfg_.goal_bonus;
    passed = true;
  }
  return r;
}

GatherFamily::GatherFamily(bool one_coin, GatherConfig cfg, CorridorConfig corridor, int horizon,
                           std::vector<double> range, double fixed_coin2_x)
    : one_coin_(one_coin),
      cfg_(cfg),
      corridor_(corridor),
      horizon_(horizon),
      fixed_coin2_x_(fixed_coin2_x) {
  spec_.names = one_coin ? std::vector<std::string>{"coin1_x"}
                         : std::vector<std::string>{"coin1_x", "coin2_x"};
  spec_.lower.assign(spec_.names.size(), range[0]);
  spec_.upper.assign(spec_.names.size(), range[1]);
}

std::unique_ptr<TaskFamily> GatherFamily::create(const ConfigReader& r, bool one_coin) {
  CorridorConfig corridor = readCorridorConfig(r.child("corridor"));
  GatherConfig cfg = readGatherConfig(r);
  int horizon = 400;
  r.get("horizon", horizon, 1, 1000000);
  std::vector<double> range{-4.5, 4.5};
  const double limit = corridor.half_width - cfg.coin_radius;
  corridor::readRange(r, "coin_range", range, -limit, limit);
  double coin2_x = 0.0;
  if (one_coin) r.get("coin2_x", coin2_x, -limit, limit);
  r.rejectUnknownKeys();
  return std::make_unique<GatherFamily>(one_coin, cfg, corridor, horizon, range, coin2_x);
}

std::unique_ptr<TaskFamily> GatherFamily::createTwoCoins(const ConfigReader& r) {
  return create(r, false);
}

std::unique_ptr<TaskFamily> GatherFamily::createOneCoin(const ConfigReader& r) {
  return create(r, true);
}

std::unique_ptr<Task> GatherFamily::makeTask(const TaskParams& p) const {
  std::vector<std::unique_ptr<Barrier>> b;
  b.push_back(std::make_unique<GatherBarrier>(name(), p[0], one_coin_ ? fixed_coin2_x_ : p[1], cfg_,
                                              corridor_));
  return std::make_unique<CorridorTask>(std::move(b), corridor_, CorridorReward::Dense);
}

}  // namespace mlps_sim
