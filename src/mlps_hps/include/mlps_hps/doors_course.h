// `doors`: a course of N doorway barriers (the obstacle course restricted to the goal family),
// with the course's sparse reward. A TPAMDP whose optimum is known in closed form with the
// scripted doorway skill (z = door_x / 10 for each barrier: return N * 5 + 100 in N decisions),
// used by the HPS learning test and benchmark. Registered by registerHpsFamilies().
#pragma once

#include <memory>

#include "mlps_sim/families/goal.h"

namespace mlps_hps {

class DoorsFamily : public mlps_sim::TaskFamily {
 public:
  static std::unique_ptr<mlps_sim::TaskFamily> create(const mlps_sim::ConfigReader& cfg);
  std::string name() const override { return "doors"; }
  const mlps_sim::ParamSpec& paramSpec() const override { return spec_; }
  int horizon() const override { return horizon_; }
  std::unique_ptr<mlps_sim::Task> makeTask(const mlps_sim::TaskParams& params) const override;

 private:
  mlps_sim::DoorwayConfig door_;
  mlps_sim::CorridorConfig corridor_;
  mlps_sim::CorridorReward reward_ = mlps_sim::CorridorReward::Sparse;
  mlps_sim::CourseRewards rewards_;
  int horizon_ = 800;
  mlps_sim::ParamSpec spec_;
};

// Adds `doors` to mlps_sim's task family registry (idempotent; registries.cpp).
void registerHpsFamilies();

}  // namespace mlps_hps
