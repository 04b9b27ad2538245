#include "mlps_skills/analysis/dtw.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mlps_skills {
namespace {

void checkPair(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, const char* what) {
  if (a.rows() < 1 || b.rows() < 1)
    throw std::invalid_argument(std::string(what) + ": trajectories need at least one step (got " +
                                std::to_string(a.rows()) + " and " + std::to_string(b.rows()) +
                                ")");
  if (a.cols() != b.cols())
    throw std::invalid_argument(std::string(what) + ": dims differ (" + std::to_string(a.cols()) +
                                " vs " + std::to_string(b.cols()) + ")");
}

// Cell cost ||a_i - b_j|| on column-major Eigen storage: element (t, d) is at p[t + d * rows].
template <int D>
inline double cellCost(const double* a, long ia, long na, const double* b, long jb, long nb,
                       long dims) {
  double s = 0.0;
  const long n = D > 0 ? D : dims;
  for (long d = 0; d < n; ++d) {
    const double diff = a[ia + d * na] - b[jb + d * nb];
    s += diff * diff;
  }
  return std::sqrt(s);
}

template <int D>
double dtwImpl(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, std::vector<double>& scratch) {
  const long n = a.rows(), m = b.rows(), dims = a.cols();
  const double* pa = a.data();
  const double* pb = b.data();
  scratch.resize(static_cast<size_t>(2 * m));
  double* prev = scratch.data();
  double* cur = prev + m;
  // Row 0: only horizontal moves.
  double acc = 0.0;
  for (long j = 0; j < m; ++j) {
    acc += cellCost<D>(pa, 0, n, pb, j, m, dims);
    prev[j] = acc;
  }
  for (long i = 1; i < n; ++i) {
    // cur[j] = c(i,j) + min(prev[j] (up), prev[j-1] (diag), cur[j-1] (left)); `left` stays in a
    // register so the loop carries one dependency instead of a store/load round trip.
    double left = prev[0] + cellCost<D>(pa, i, n, pb, 0, m, dims);
    cur[0] = left;
    for (long j = 1; j < m; ++j) {
      const double best = std::min(std::min(prev[j], prev[j - 1]), left);
      left = best + cellCost<D>(pa, i, n, pb, j, m, dims);
      cur[j] = left;
    }
    std::swap(prev, cur);
  }
  return prev[m - 1];
}

}  // namespace

double dtw(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, std::vector<double>& scratch) {
  checkPair(a, b, "dtw");
  switch (a.cols()) {
    case 1:
      return dtwImpl<1>(a, b, scratch);
    case 2:
      return dtwImpl<2>(a, b, scratch);
    case 3:
      return dtwImpl<3>(a, b, scratch);
    default:
      return dtwImpl<0>(a, b, scratch);
  }
}

double dtw(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  std::vector<double> scratch;
  return dtw(a, b, scratch);
}

Eigen::MatrixXd resampleTrajectory(const Eigen::MatrixXd& traj, int length) {
  if (traj.rows() < 1) throw std::invalid_argument("resampleTrajectory: trajectory has no steps");
  if (length < 1)
    throw std::invalid_argument("resampleTrajectory: length " + std::to_string(length) +
                                " must be >= 1");
  Eigen::MatrixXd out(length, traj.cols());
  const long n = traj.rows();
  if (n == 1 || length == 1) {  // nothing to interpolate: repeat (or keep) the first step
    for (int t = 0; t < length; ++t) out.row(t) = traj.row(0);
    return out;
  }
  const double scale = static_cast<double>(n - 1) / static_cast<double>(length - 1);
  for (int t = 0; t < length; ++t) {
    const double s = t * scale;
    const long lo = std::min(static_cast<long>(std::floor(s)), n - 2);
    const double w = s - static_cast<double>(lo);
    out.row(t) = (1.0 - w) * traj.row(lo) + w * traj.row(lo + 1);
  }
  return out;
}

double pointwiseDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  checkPair(a, b, "pointwiseDistance");
  const long len = std::max(a.rows(), b.rows());
  const Eigen::MatrixXd ra = a.rows() == len ? a : resampleTrajectory(a, static_cast<int>(len));
  const Eigen::MatrixXd rb = b.rows() == len ? b : resampleTrajectory(b, static_cast<int>(len));
  return (ra - rb).rowwise().norm().sum();
}

}  // namespace mlps_skills
