// Helpers shared by the core tests: environments from registry names and simple controllers.
#pragma once

#include <Eigen/Core>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include "mlps_sim/env.h"

namespace mlps_sim {
namespace test {

inline std::unique_ptr<Env> makeEnv(const std::string& robot, const std::string& family,
                                    const std::string& family_yaml = "{}") {
  return mlps_sim::makeEnv(robot, ConfigReader::fromString("{}", "robot"), family,
                           ConfigReader::fromString(family_yaml, "family"));
}

// Proportional controller for the point robot toward a planar target, saturated at +-1.
inline std::vector<double> towards(const Eigen::Vector2d& pos, const Eigen::Vector2d& target,
                                   double gain = 1.0) {
  Eigen::Vector2d a = gain * (target - pos);
  return {std::clamp(a.x(), -1.0, 1.0), std::clamp(a.y(), -1.0, 1.0)};
}

}  // namespace test
}  // namespace mlps_sim
