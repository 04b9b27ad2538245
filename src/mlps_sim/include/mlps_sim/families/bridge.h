// bridge (wind): a chasm across the corridor around the midlane with a narrow bridge over it;
// while the robot is on the bridge a cross wind drifts it sideways at a hidden speed. The wind
// blows over the whole chasm above deck height, so it keeps pushing a robot that slips off the
// edge (instead of letting it hang on the edge).
#pragma once

#include "mlps_sim/families/corridor.h"

namespace mlps_sim {

struct BridgeConfig {
  double midlane = 10.0;
  double length = 26.0;       // goal at (0, length)
  double chasm_length = 8.0;  // the chasm spans midlane +- chasm_length / 2 along y
  double bridge_width = 3.0;
  double bridge_x = 0.0;     // bridge centre line
  double drift_scale = 0.5;  // drift speed (m/s) per unit of the hidden wind parameter
  double goal_bonus = 20.0;
};
BridgeConfig readBridgeConfig(const ConfigReader& r, const CorridorConfig& corridor);

class BridgeBarrier : public Barrier {
 public:
  BridgeBarrier(double wind, BridgeConfig cfg, CorridorConfig corridor);
  std::string family() const override { return "bridge"; }
  double midlane() const override { return cfg_.midlane; }
  double length() const override { return cfg_.length; }
  void buildScene(double origin_y, const std::string& prefix, Scene& scene) const override;
  void begin(const Eigen::Vector2d& local) override;
  void beforeStep(World& world, const Eigen::Vector2d& local) override;
  double step(const World& world, const Eigen::Vector2d& local, bool& passed) override;

  // Whether the base is over the chasm and above deck height (where the wind blows).
  bool inWind(const Eigen::Vector2d& local, double base_z) const;
  double wind() const { return wind_; }

 private:
  double wind_;
  BridgeConfig cfg_;
  CorridorConfig corridor_;
  double prev_dist_ = 0.0;
};

class BridgeFamily : public TaskFamily {
 public:
  BridgeFamily(BridgeConfig cfg, CorridorConfig corridor, int horizon, double wind_lo,
               double wind_hi);
  static std::unique_ptr<TaskFamily> create(const ConfigReader& cfg);
  std::string name() const override { return "bridge"; }
  const ParamSpec& paramSpec() const override { return spec_; }
  int horizon() const override { return horizon_; }
  std::unique_ptr<Task> makeTask(const TaskParams& params) const override;

 private:
  BridgeConfig cfg_;
  CorridorConfig corridor_;
  int horizon_;
  ParamSpec spec_;
};

}  // namespace mlps_sim
