// The DTW vs pointwise-distance consistency measure of dtw_cv (mlps_skills/distance_cv.h).
#include <gtest/gtest.h>

#include <cmath>

#include "mlps_skills/analysis/distance_cv.h"
#include "mlps_skills/analysis/dtw.h"

namespace mlps_skills {
namespace {

// 60 steps along +y at 0.5 per step after waiting `delay` steps, stopping at y = 20, at a fixed
// offset in the (x, z) plane: the same motion started at a different time.
Eigen::MatrixXd walk(int delay, double ox, double oz, double y0 = 0.0) {
  Eigen::MatrixXd t(60, 3);
  for (int i = 0; i < 60; ++i) {
    t(i, 0) = ox;
    t(i, 1) = y0 + std::min(std::max(i - delay, 0), 40) * 0.5;
    t(i, 2) = oz;
  }
  return t;
}

TEST(DistanceCv, DistancesFollowTheSmoothnessLossAndTheMeanPointwiseGap) {
  DistanceSettings s;
  s.length = 0;
  const Eigen::MatrixXd a = walk(0, 0, 0), b = walk(5, 0, 0), c = walk(0, 1.5, 0);
  EXPECT_DOUBLE_EQ(dtwDistance(a, b, s), dtw(a, b) / 120.0);
  s.norm = DtwNormalization::Sum;
  EXPECT_DOUBLE_EQ(dtwDistance(a, b, s), dtw(a, b));
  // A constant offset: every step is 1.5 apart, and that is the mean pointwise distance.
  EXPECT_NEAR(euclideanDistance(a, c, s), 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(euclideanDistance(a, a, s), 0.0);
  // Resampled to 50 steps first, as dtw_length does (a resampled constant offset stays 1.5).
  s.length = 50;
  EXPECT_NEAR(euclideanDistance(a, c, s), 1.5, 1e-12);
  EXPECT_DOUBLE_EQ(dtwDistance(a, b, s), dtw(resampleTrajectory(a, 50), resampleTrajectory(b, 50)));
}

TEST(DistanceCv, CoefficientOfVariationIsPopulationStdOverMean) {
  EXPECT_DOUBLE_EQ(coefficientOfVariation({2.0, 2.0, 2.0}), 0.0);
  EXPECT_DOUBLE_EQ(coefficientOfVariation({1.0, 3.0}), 0.5);
  EXPECT_TRUE(std::isnan(coefficientOfVariation({4.0})));  // no pairs to compare
  EXPECT_TRUE(std::isnan(coefficientOfVariation({})));
  EXPECT_TRUE(std::isnan(coefficientOfVariation({0.0, 0.0})));
}

TEST(DistanceCv, TimeShiftedRolloutsVaryLessUnderDtwThanPointwise) {
  // Per task: three rollouts with different start delays, their (x, z) offsets at the corners of
  // an equilateral triangle (every pair is the same distance apart in space). Neighbouring tasks
  // are 2 apart in x. DTW aligns the delays away; the pointwise distance grows with them.
  const double r = 0.5;
  const int delays[3] = {0, 4, 12};
  std::vector<std::vector<Eigen::MatrixXd>> trajs;
  for (int task = 0; task < 3; ++task) {
    std::vector<Eigen::MatrixXd> eps;
    for (int e = 0; e < 3; ++e) {
      const double a = 2.0 * M_PI * e / 3.0;
      eps.push_back(walk(delays[(e + task) % 3], 2.0 * task + r * std::cos(a), r * std::sin(a)));
    }
    trajs.push_back(eps);
  }
  DistanceSettings s;  // the skill configs' dtw_length 50, mean normalization
  DistanceCvResult res = distanceCv(trajs, s);
  int same = 0, neighbour = 0;
  for (const auto& p : res.pairs) {
    if (p.same_task) {
      ++same;
      EXPECT_EQ(p.task_a, p.task_b);
      EXPECT_LT(p.episode_a, p.episode_b);
    } else {
      ++neighbour;
      EXPECT_EQ(p.task_b, p.task_a + 1);
    }
  }
  EXPECT_EQ(same, 3 * 3);       // 3 pairs in each of 3 tasks
  EXPECT_EQ(neighbour, 2 * 9);  // every episode pair of tasks (0, 1) and (1, 2)
  EXPECT_LT(res.same_dtw, res.same_euclidean);
  EXPECT_LT(res.neighbour_dtw, res.neighbour_euclidean);
  // And by a margin, not by rounding: the delays dominate the pointwise distance.
  EXPECT_LT(res.same_dtw, 0.5 * res.same_euclidean);
  // Without delays both distances see the same constant gap: both CVs vanish.
  std::vector<std::vector<Eigen::MatrixXd>> aligned{trajs[0]};
  for (int e = 0; e < 3; ++e) {
    const double a = 2.0 * M_PI * e / 3.0;
    aligned[0][e] = walk(0, r * std::cos(a), r * std::sin(a));
  }
  DistanceCvResult flat = distanceCv(aligned, s);
  EXPECT_NEAR(flat.same_euclidean, 0.0, 1e-9);
  EXPECT_NEAR(flat.same_dtw, 0.0, 1e-9);
}

TEST(DistanceCv, RejectsEmptyAndMismatchedTrajectories) {
  DistanceSettings s;
  s.length = 0;
  std::vector<std::vector<Eigen::MatrixXd>> bad{{walk(0, 0, 0), Eigen::MatrixXd(0, 3)}};
  EXPECT_THROW(distanceCv(bad, s), std::invalid_argument);
  std::vector<std::vector<Eigen::MatrixXd>> dims{{walk(0, 0, 0), Eigen::MatrixXd::Zero(5, 2)}};
  EXPECT_THROW(distanceCv(dims, s), std::invalid_argument);
}

}  // namespace
}  // namespace mlps_skills
