#include "mlps_skills/runtime/skill.h"

#include <cmath>
#include <stdexcept>

namespace mlps_skills {

const char* toString(SkillKind kind) {
  return kind == SkillKind::Parameterized ? "parameterized" : "discrete";
}

SkillKind skillKindFromString(const std::string& s) {
  if (s == "parameterized") return SkillKind::Parameterized;
  if (s == "discrete") return SkillKind::Discrete;
  throw std::invalid_argument("unknown skill kind '" + s + "'; allowed: parameterized, discrete");
}

void validateInfo(const SkillInfo& info) {
  const std::string who = "skill '" + info.name + "': ";
  if (info.z_dim < 0) throw std::invalid_argument(who + "z_dim must be >= 0");
  if ((info.kind == SkillKind::Discrete) != (info.z_dim == 0)) {
    throw std::invalid_argument(who + "kind " + toString(info.kind) + " with z_dim " +
                                std::to_string(info.z_dim) +
                                " (discrete skills have z_dim 0, parameterized ones > 0)");
  }
  if (static_cast<int>(info.z_lower.size()) != info.z_dim ||
      static_cast<int>(info.z_upper.size()) != info.z_dim) {
    throw std::invalid_argument(who + "bounds have " + std::to_string(info.z_lower.size()) + "/" +
                                std::to_string(info.z_upper.size()) + " entries; z_dim is " +
                                std::to_string(info.z_dim));
  }
  for (int i = 0; i < info.z_dim; ++i) {
    if (!(info.z_lower[i] <= info.z_upper[i]) || !std::isfinite(info.z_lower[i]) ||
        !std::isfinite(info.z_upper[i])) {
      throw std::invalid_argument(
          who + "bounds of z[" + std::to_string(i) + "] are [" + std::to_string(info.z_lower[i]) +
          ", " + std::to_string(info.z_upper[i]) + "]; need finite lower <= upper");
    }
  }
  if (info.duration < 1) {
    throw std::invalid_argument(who + "duration " + std::to_string(info.duration) +
                                "; must be >= 1 step");
  }
}

void validateZ(const SkillInfo& info, const std::vector<double>& z, bool check_bounds) {
  const std::string who = "skill '" + info.name + "': ";
  if (static_cast<int>(z.size()) != info.z_dim) {
    throw std::invalid_argument(who + "z has length " + std::to_string(z.size()) + "; expected " +
                                std::to_string(info.z_dim));
  }
  for (int i = 0; i < info.z_dim; ++i) {
    if (!std::isfinite(z[i])) {
      throw std::invalid_argument(who + "z[" + std::to_string(i) + "] is not finite");
    }
    if (check_bounds && (z[i] < info.z_lower[i] || z[i] > info.z_upper[i])) {
      throw std::invalid_argument(who + "z[" + std::to_string(i) + "] = " + std::to_string(z[i]) +
                                  " is outside [" + std::to_string(info.z_lower[i]) + ", " +
                                  std::to_string(info.z_upper[i]) + "]");
    }
  }
}

}  // namespace mlps_skills
