// Skill parameter bounds (Sec. 3.2, "New action space constraint"): the t% central range of the
// z collected by repeated meta-tests, per dimension, so the mid-level policy never picks z in the
// "unreliable" gaps between the main cluster and outliers.
#pragma once

#include <vector>

namespace mlps_skills {

struct ParamBounds {
  std::vector<double> lower, upper;
  int dim() const { return static_cast<int>(lower.size()); }
  // Maps u in [-1, 1]^d (a tanh output) affinely onto [lower, upper] (u is clamped first).
  std::vector<double> fromUnit(const std::vector<double>& u) const;
  // Inverse of fromUnit for z inside the bounds (a zero-width dim maps to 0).
  std::vector<double> toUnit(const std::vector<double>& z) const;
  bool contains(const std::vector<double>& z) const;
};

// Per dimension, [P((100-t)/2), P(100-(100-t)/2)] with linearly interpolated percentiles (numpy's
// default), t in [90, 100). Throws std::invalid_argument for t out of range, no samples, samples
// of different sizes or non-finite values, naming what is wrong. Samples of size 0 (discrete
// skills) give empty bounds.
ParamBounds centralRange(const std::vector<std::vector<double>>& z, double t);

// The q-th percentile (q in [0, 100]) with linear interpolation between order statistics.
double percentile(std::vector<double> values, double q);

}  // namespace mlps_skills
