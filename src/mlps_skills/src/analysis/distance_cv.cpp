#include "mlps_skills/analysis/distance_cv.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "mlps_skills/analysis/dtw.h"

namespace mlps_skills {

namespace {

Eigen::MatrixXd prepared(const Eigen::MatrixXd& t, const DistanceSettings& s) {
  return s.length > 0 ? resampleTrajectory(t, s.length) : t;
}

}  // namespace

double dtwDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const DistanceSettings& s) {
  // The trainer's own path (dtwCross), so that the numbers are the smoothness loss's.
  return dtwCross({prepared(a, s)}, {prepared(b, s)}, s.norm)(0, 0);
}

double euclideanDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                         const DistanceSettings& s) {
  const Eigen::MatrixXd ra = prepared(a, s), rb = prepared(b, s);
  const double len = static_cast<double>(std::max(ra.rows(), rb.rows()));
  return pointwiseDistance(ra, rb) / len;
}

double coefficientOfVariation(const std::vector<double>& v) {
  if (v.size() < 2) return std::numeric_limits<double>::quiet_NaN();
  double mean = 0;
  for (double x : v) mean += x;
  mean /= static_cast<double>(v.size());
  if (mean == 0.0) return std::numeric_limits<double>::quiet_NaN();
  double var = 0;
  for (double x : v) var += (x - mean) * (x - mean);
  var /= static_cast<double>(v.size());
  return std::sqrt(var) / mean;
}

DistanceCvResult distanceCv(const std::vector<std::vector<Eigen::MatrixXd>>& trajs,
                            const DistanceSettings& s) {
  DistanceCvResult r;
  auto add = [&](int ta, int ea, int tb, int eb) {
    TrajectoryPair p;
    p.task_a = ta;
    p.episode_a = ea;
    p.task_b = tb;
    p.episode_b = eb;
    p.same_task = ta == tb;
    p.dtw = dtwDistance(trajs[ta][ea], trajs[tb][eb], s);
    p.euclidean = euclideanDistance(trajs[ta][ea], trajs[tb][eb], s);
    r.pairs.push_back(p);
  };
  const int n = static_cast<int>(trajs.size());
  for (int t = 0; t < n; ++t) {
    const int m = static_cast<int>(trajs[t].size());
    for (int e = 0; e < m; ++e) {
      if (trajs[t][e].rows() < 1) {
        throw std::invalid_argument("distanceCv: episode " + std::to_string(e) + " of task " +
                                    std::to_string(t) + " has no steps");
      }
      for (int f = e + 1; f < m; ++f) add(t, e, t, f);
    }
    if (t + 1 < n) {
      for (int e = 0; e < m; ++e)
        for (int f = 0; f < static_cast<int>(trajs[t + 1].size()); ++f) add(t, e, t + 1, f);
    }
  }
  std::vector<double> sd, se, nd, ne;
  for (const auto& p : r.pairs) {
    (p.same_task ? sd : nd).push_back(p.dtw);
    (p.same_task ? se : ne).push_back(p.euclidean);
  }
  r.same_dtw = coefficientOfVariation(sd);
  r.same_euclidean = coefficientOfVariation(se);
  r.neighbour_dtw = coefficientOfVariation(nd);
  r.neighbour_euclidean = coefficientOfVariation(ne);
  return r;
}

}  // namespace mlps_skills
