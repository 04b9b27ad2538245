// forward: gym-style forward locomotion on an open plane, the sanity anchor for learning on the
// Ant (plain SAC of this codebase against the published SAC curve). No hidden parameter.
// Reward per control step: forward_weight * x velocity + healthy_reward - ctrl_cost_weight *
// |ctrl|^2 (gym Ant-v4 without contact forces); the episode ends when the robot is unhealthy.
#pragma once

#include "mlps_sim/task.h"

namespace mlps_sim {

struct ForwardConfig {
  int horizon = 1000;
  double forward_weight = 1.0;
  double healthy_reward = 1.0;
  double ctrl_cost_weight = 0.5;
  double floor_half_size = 100.0;  // square floor, metres from the origin
};

class ForwardTask : public Task {
 public:
  explicit ForwardTask(ForwardConfig cfg) : cfg_(cfg) {}
  void buildScene(Scene& scene) const override;
  ObsLayout observationLayout(const Robot& robot) const override;
  Eigen::Vector3d robotStart() const override { return Eigen::Vector3d::Zero(); }
  void reset(World& world, Rng& rng) override;
  void beforeStep(World& world) override;
  TaskStep afterStep(World& world) override;
  void observe(const World& world, double* out) const override;

 private:
  ForwardConfig cfg_;
  double x_before_ = 0.0;
};

class ForwardFamily : public TaskFamily {
 public:
  explicit ForwardFamily(ForwardConfig cfg) : cfg_(cfg) {}
  static std::unique_ptr<TaskFamily> create(const ConfigReader& cfg);
  std::string name() const override { return "forward"; }
  const ParamSpec& paramSpec() const override { return spec_; }
  int horizon() const override { return cfg_.horizon; }
  std::unique_ptr<Task> makeTask(const TaskParams& params) const override;

 private:
  ForwardConfig cfg_;
  ParamSpec spec_;
};

}  // namespace mlps_sim
