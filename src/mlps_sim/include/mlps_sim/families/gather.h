// gather (coins): two coins on the way to the goal whose x positions are hidden; they count in
// order (the second only after the first), and the goal only after both. `gather_one_coin`
// varies only the first coin (the second stays at a configured x).
#pragma once

#include "mlps_sim/families/corridor.h"

namespace mlps_sim {

struct GatherConfig {
  double midlane = 8.0;
  double length = 16.0;  // goal at (0, length)
  double coin1_y = 5.0;  // barrier-local y of the coins
  double coin2_y = 11.0;
  double coin_radius = 1.0;  // gathered when the base is this close (planar)
  double coin_bonus = 10.0;
  double goal_bonus = 20.0;
};
GatherConfig readGatherConfig(const ConfigReader& r);

class GatherBarrier : public Barrier {
 public:
  GatherBarrier(std::string family, double coin1_x, double coin2_x, GatherConfig cfg,
                CorridorConfig corridor);
  std::string family() const override { return family_; }
  double midlane() const override { return cfg_.midlane; }
  double length() const override { return cfg_.length; }
  void buildScene(double origin_y, const std::string& prefix, Scene& scene) const override;
  void begin(const Eigen::Vector2d& local) override;
  double step(const World& world, const Eigen::Vector2d& local, bool& passed) override;
  int coinsGathered() const override { return coins_; }

 private:
  // What the robot heads for next: coin 1, coin 2, then the goal.
  Eigen::Vector2d target() const;

  std::string family_;
  Eigen::Vector2d coin1_, coin2_;
  GatherConfig cfg_;
  CorridorConfig corridor_;
  int coins_ = 0;
  double prev_dist_ = 0.0;
};

class GatherFamily : public TaskFamily {
 public:
  // one_coin: the hidden parameter is coin 1's x only; coin 2 stays at fixed_coin2_x.
  GatherFamily(bool one_coin, GatherConfig cfg, CorridorConfig corridor, int horizon,
               std::vector<double> range, double fixed_coin2_x);
  static std::unique_ptr<TaskFamily> createTwoCoins(const ConfigReader& cfg);
  static std::unique_ptr<TaskFamily> createOneCoin(const ConfigReader& cfg);
  std::string name() const override { return one_coin_ ? "gather_one_coin" : "gather"; }
  const ParamSpec& paramSpec() const override { return spec_; }
  int horizon() const override { return horizon_; }
  std::unique_ptr<Task> makeTask(const TaskParams& params) const override;

 private:
  static std::unique_ptr<TaskFamily> create(const ConfigReader& cfg, bool one_coin);

  bool one_coin_;
  GatherConfig cfg_;
  CorridorConfig corridor_;
  int horizon_;
  double fixed_coin2_x_;
  ParamSpec spec_;
};

}  // namespace mlps_sim
