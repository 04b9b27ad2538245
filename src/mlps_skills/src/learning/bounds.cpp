#include "mlps_skills/learning/bounds.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace mlps_skills {

double percentile(std::vector<double> values, double q) {
  if (values.empty()) throw std::invalid_argument("percentile of no values");
  if (!(q >= 0.0 && q <= 100.0))
    throw std::invalid_argument("percentile q " + std::to_string(q) + " not in [0, 100]");
  std::sort(values.begin(), values.end());
  const double pos = q / 100.0 * static_cast<double>(values.size() - 1);
  const auto lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, values.size() - 1);
  const double w = pos - static_cast<double>(lo);
  return values[lo] + w * (values[hi] - values[lo]);
}

ParamBounds centralRange(const std::vector<std::vector<double>>& z, double t) {
  if (!(t >= 90.0 && t < 100.0)) {
    std::ostringstream ss;
    ss << "centralRange: t = " << t << " is invalid; allowed: t in [90, 100)";
    throw std::invalid_argument(ss.str());
  }
  if (z.empty()) throw std::invalid_argument("centralRange: no z samples collected");
  const size_t d = z[0].size();
  for (size_t i = 0; i < z.size(); ++i) {
    if (z[i].size() != d)
      throw std::invalid_argument("centralRange: sample " + std::to_string(i) + " has " +
                                  std::to_string(z[i].size()) + " dims, sample 0 has " +
                                  std::to_string(d));
    for (size_t k = 0; k < d; ++k)
      if (!std::isfinite(z[i][k]))
        throw std::invalid_argument("centralRange: sample " + std::to_string(i) + " dim " +
                                    std::to_string(k) + " is not finite");
  }
  const double tail = (100.0 - t) / 2.0;
  ParamBounds b;
  std::vector<double> column(z.size());
  for (size_t k = 0; k < d; ++k) {
    for (size_t i = 0; i < z.size(); ++i) column[i] = z[i][k];
    b.lower.push_back(percentile(column, tail));
    b.upper.push_back(percentile(column, 100.0 - tail));
  }
  return b;
}

std::vector<double> ParamBounds::fromUnit(const std::vector<double>& u) const {
  if (u.size() != lower.size())
    throw std::invalid_argument("ParamBounds::fromUnit: got " + std::to_string(u.size()) +
                                " values for " + std::to_string(lower.size()) + " dims");
  std::vector<double> z(u.size());
  for (size_t k = 0; k < u.size(); ++k) {
    const double c = std::clamp(u[k], -1.0, 1.0);
    z[k] = lower[k] + 0.5 * (c + 1.0) * (upper[k] - lower[k]);
  }
  return z;
}

std::vector<double> ParamBounds::toUnit(const std::vector<double>& z) const {
  if (z.size() != lower.size())
    throw std::invalid_argument("ParamBounds::toUnit: got " + std::to_string(z.size()) +
                                " values for " + std::to_string(lower.size()) + " dims");
  std::vector<double> u(z.size());
  for (size_t k = 0; k < z.size(); ++k) {
    const double w = upper[k] - lower[k];
    u[k] = w > 0 ? 2.0 * (z[k] - lower[k]) / w - 1.0 : 0.0;
  }
  return u;
}

bool ParamBounds::contains(const std::vector<double>& z) const {
  if (z.size() != lower.size()) return false;
  for (size_t k = 0; k < z.size(); ++k)
    if (!(z[k] >= lower[k] && z[k] <= upper[k])) return false;
  return true;
}

}  // namespace mlps_skills
