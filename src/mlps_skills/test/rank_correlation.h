// Spearman rank correlation for the tests that check an embedding against a hidden parameter.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "mlps_skills/learning/meta_test.h"

namespace mlps_skills {
namespace test {

// No ties expected (continuous values).
inline double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  auto ranks = [](const std::vector<double>& v) {
    std::vector<size_t> idx(v.size());
    for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](size_t x, size_t y) { return v[x] < v[y]; });
    std::vector<double> r(v.size());
    for (size_t i = 0; i < idx.size(); ++i) r[idx[i]] = static_cast<double>(i);
    return r;
  };
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double n = static_cast<double>(a.size()), mean = (n - 1) / 2;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - mean) * (rb[i] - mean);
    saa += (ra[i] - mean) * (ra[i] - mean);
    sbb += (rb[i] - mean) * (rb[i] - mean);
  }
  return sab / std::sqrt(saa * sbb);
}

// How well a meta-test's inferred z orders its tasks by the first hidden parameter: the largest
// |Spearman(param, z_d)| over the z dims.
inline double bestDimSpearman(const MetaTestResult& r) {
  std::vector<double> param(r.tasks.size());
  for (size_t i = 0; i < r.tasks.size(); ++i) param[i] = r.tasks[i].params.at(0);
  double best = 0;
  const size_t dims = r.tasks.empty() ? 0 : r.tasks[0].z.size();
  for (size_t d = 0; d < dims; ++d) {
    std::vector<double> z(r.tasks.size());
    for (size_t i = 0; i < r.tasks.size(); ++i) z[i] = r.tasks[i].z.at(d);
    best = std::max(best, std::abs(spearman(param, z)));
  }
  return best;
}

// Over all task pairs: Spearman(|param_i - param_j|, |z_i - z_j|). Unlike a single z dim, it does
// not depend on the direction in z-space along which the encoder orders the tasks
// (docs/experiments/embedding.md's embedding number, make_report.py's distance_spearman).
inline double pairwiseDistanceSpearman(const MetaTestResult& r) {
  std::vector<double> param_dist, z_dist;
  for (size_t i = 0; i < r.tasks.size(); ++i)
    for (size_t j = i + 1; j < r.tasks.size(); ++j) {
      param_dist.push_back(std::abs(r.tasks[i].params.at(0) - r.tasks[j].params.at(0)));
      double d2 = 0;
      for (size_t k = 0; k < r.tasks[i].z.size(); ++k) {
        const double d = r.tasks[i].z[k] - r.tasks[j].z.at(k);
        d2 += d * d;
      }
      z_dist.push_back(std::sqrt(d2));
    }
  return spearman(param_dist, z_dist);
}

}  // namespace test
}  // namespace mlps_skills
