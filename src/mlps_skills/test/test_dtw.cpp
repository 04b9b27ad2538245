#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mlps_skills/analysis/dtw.h"

namespace mlps_skills {
namespace {

Eigen::MatrixXd column(std::initializer_list<double> v) {
  Eigen::MatrixXd m(static_cast<long>(v.size()), 1);
  long i = 0;
  for (double x : v) m(i++, 0) = x;
  return m;
}

Eigen::MatrixXd randomWalk(int steps, int dims, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd m(steps, dims);
  m.row(0).setZero();
  for (int t = 1; t < steps; ++t)
    for (int d = 0; d < dims; ++d) m(t, d) = m(t - 1, d) + n(rng);
  return m;
}

// Plain full-table DTW, the textbook recurrence, as an independent reference.
double referenceDtw(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  const long n = a.rows(), m = b.rows();
  Eigen::MatrixXd D = Eigen::MatrixXd::Constant(n + 1, m + 1, INFINITY);
  D(0, 0) = 0;
  for (long i = 1; i <= n; ++i)
    for (long j = 1; j <= m; ++j)
      D(i, j) = (a.row(i - 1) - b.row(j - 1)).norm() +
                std::min({D(i - 1, j), D(i, j - 1), D(i - 1, j - 1)});
  return D(n, m);
}

TEST(Dtw, IdentityIsZero) {
  const auto a = randomWalk(50, 2, 1);
  EXPECT_DOUBLE_EQ(dtw(a, a), 0.0);
}

TEST(Dtw, IsSymmetric) {
  const auto a = randomWalk(40, 3, 2), b = randomWalk(55, 3, 3);
  EXPECT_NEAR(dtw(a, b), dtw(b, a), 1e-9);
  EXPECT_GT(dtw(a, b), 0.0);
}

TEST(Dtw, HandComputedOneDimensional) {
  // a = [0, 1, 2], b = [0, 2]: best path (0,0) (1,0)|(1,1) (2,1): costs 0 + 1 + 0 = 1.
  EXPECT_DOUBLE_EQ(dtw(column({0, 1, 2}), column({0, 2})), 1.0);
  // a repeated sample is absorbed for free: [1, 1, 2, 3] vs [1, 2, 3].
  EXPECT_DOUBLE_EQ(dtw(column({1, 1, 2, 3}), column({1, 2, 3})), 0.0);
  // Single steps: just the cell cost.
  EXPECT_DOUBLE_EQ(dtw(column({3}), column({-1})), 4.0);
  // One step against many: every cell is on the path. |0-1| + |0-2| + |0-3| = 6.
  EXPECT_DOUBLE_EQ(dtw(column({0}), column({1, 2, 3})), 6.0);
}

TEST(Dtw, HandComputedTwoDimensionalUsesEuclideanCellCost) {
  Eigen::MatrixXd a(2, 2), b(2, 2);
  a << 0, 0, 3, 4;
  b << 0, 0, 0, 0;
  // Paths: diag (0 + 5), or via (0,1)/(1,0): 0 + 0 + 5 or 0 + 5 + 5. Minimum 5 (= ||(3,4)||).
  EXPECT_DOUBLE_EQ(dtw(a, b), 5.0);
}

TEST(Dtw, MatchesFullTableReferenceForManyDims) {
  for (int dims : {1, 2, 3, 5}) {
    const auto a = randomWalk(31, dims, 10 + dims), b = randomWalk(23, dims, 20 + dims);
    EXPECT_NEAR(dtw(a, b), referenceDtw(a, b), 1e-9) << dims << " dims";
  }
}

TEST(Dtw, TimeShiftedCopyIsCloserUnderDtwThanPointwise) {
  // The paper's Figure: the same path traversed with a delay. Pointwise comparison sees a large
  // gap at every step; DTW aligns the two and only pays for the few warped steps.
  const int steps = 100, shift = 10;
  Eigen::MatrixXd a(steps, 2), b(steps, 2);
  for (int t = 0; t < steps; ++t) {
    const double s = t / double(steps - 1), sd = std::max(0, t - shift) / double(steps - 1);
    a.row(t) << 10 * s, std::sin(6 * s);
    b.row(t) << 10 * sd, std::sin(6 * sd);
  }
  const double d_dtw = dtw(a, b), d_pw = pointwiseDistance(a, b);
  EXPECT_LT(d_dtw, 0.2 * d_pw) << "dtw " << d_dtw << " pointwise " << d_pw;
  // Another task's trajectory (a different path) stays far under DTW too.
  Eigen::MatrixXd c = a;
  c.col(1).array() += 3.0;
  EXPECT_GT(dtw(a, c), 5 * d_dtw);
}

TEST(Dtw, ScratchOverloadGivesSameResult) {
  const auto a = randomWalk(30, 2, 5), b = randomWalk(45, 2, 6);
  std::vector<double> scratch;
  EXPECT_EQ(dtw(a, b, scratch), dtw(a, b));
  EXPECT_EQ(dtw(b, a, scratch), dtw(b, a));  // reuse with a different length
}

TEST(Dtw, RejectsMismatchedOrEmptyInput) {
  EXPECT_THROW(dtw(Eigen::MatrixXd(3, 2), Eigen::MatrixXd(3, 3)), std::invalid_argument);
  EXPECT_THROW(dtw(Eigen::MatrixXd(0, 2), Eigen::MatrixXd(3, 2)), std::invalid_argument);
}

TEST(Pointwise, ResamplesTheShorterTrajectory) {
  // [0, 2] resampled to 3 steps is [0, 1, 2], equal to a: distance 0.
  EXPECT_DOUBLE_EQ(pointwiseDistance(column({0, 1, 2}), column({0, 2})), 0.0);
  EXPECT_DOUBLE_EQ(pointwiseDistance(column({0, 0}), column({1, 2})), 3.0);
}

TEST(Resample, KeepsEndpointsAndInterpolatesLinearly) {
  Eigen::MatrixXd t(3, 2);
  t << 0, 10, 1, 20, 3, 40;
  const auto r = resampleTrajectory(t, 5);
  ASSERT_EQ(r.rows(), 5);
  EXPECT_DOUBLE_EQ(r(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(r(1, 0), 0.5);
  EXPECT_DOUBLE_EQ(r(2, 1), 20.0);
  EXPECT_DOUBLE_EQ(r(3, 0), 2.0);
  EXPECT_DOUBLE_EQ(r(4, 1), 40.0);
  const auto down = resampleTrajectory(t, 2);
  EXPECT_DOUBLE_EQ(down(1, 0), 3.0);
  EXPECT_EQ(resampleTrajectory(column({7}), 4), Eigen::MatrixXd::Constant(4, 1, 7.0));
  EXPECT_THROW(resampleTrajectory(t, 0), std::invalid_argument);
}

}  // namespace
}  // namespace mlps_skills
