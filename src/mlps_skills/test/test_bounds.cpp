#include <gtest/gtest.h>

#include <random>

#include "mlps_skills/learning/bounds.h"

namespace mlps_skills {
namespace {

TEST(Percentile, MatchesNumpyLinearInterpolation) {
  // numpy.percentile([1, 2, 3, 4], [0, 25, 50, 95, 100]) = 1, 1.75, 2.5, 3.85, 4
  const std::vector<double> v{4, 1, 3, 2};
  EXPECT_DOUBLE_EQ(percentile(v, 0), 1.0);
  EXPECT_DOUBLE_EQ(percentile(v, 25), 1.75);
  EXPECT_DOUBLE_EQ(percentile(v, 50), 2.5);
  EXPECT_NEAR(percentile(v, 95), 3.85, 1e-12);
  EXPECT_DOUBLE_EQ(percentile(v, 100), 4.0);
}

TEST(CentralRange, ExcludesOutliersPerDimension) {
  // 0..99 in dim 0, with two far outliers; dim 1 is a constant cluster with one outlier.
  std::vector<std::vector<double>> z;
  for (int i = 0; i < 100; ++i) z.push_back({double(i), 1.0});
  z.push_back({1000.0, 1.0});
  z.push_back({-1000.0, -50.0});
  const auto b = centralRange(z, 95.0);
  ASSERT_EQ(b.dim(), 2);
  // 102 samples, 2.5% -> position 2.525 between sorted[2] = 1 and sorted[3] = 2.
  EXPECT_NEAR(b.lower[0], 1.525, 1e-9);
  EXPECT_NEAR(b.upper[0], 97.475, 1e-9);
  EXPECT_DOUBLE_EQ(b.lower[1], 1.0);
  EXPECT_DOUBLE_EQ(b.upper[1], 1.0);
  EXPECT_TRUE(b.contains({50.0, 1.0}));
  EXPECT_FALSE(b.contains({1000.0, 1.0}));
}

TEST(CentralRange, CoversTheRequestedShareOfAGaussianCluster) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> n(2.0, 0.5);
  std::vector<std::vector<double>> z;
  for (int i = 0; i < 20000; ++i) z.push_back({n(rng)});
  const auto b = centralRange(z, 90.0);
  // +-1.645 sigma holds the central 90% of a Gaussian.
  EXPECT_NEAR(b.lower[0], 2.0 - 1.645 * 0.5, 0.03);
  EXPECT_NEAR(b.upper[0], 2.0 + 1.645 * 0.5, 0.03);
}

TEST(CentralRange, RejectsBadInput) {
  const std::vector<std::vector<double>> z{{0.0}, {1.0}};
  EXPECT_THROW(centralRange(z, 89.9), std::invalid_argument);
  EXPECT_THROW(centralRange(z, 100.0), std::invalid_argument);
  EXPECT_THROW(centralRange({}, 95.0), std::invalid_argument);
  EXPECT_THROW(centralRange({{0.0}, {1.0, 2.0}}, 95.0), std::invalid_argument);
  EXPECT_THROW(centralRange({{0.0}, {NAN}}, 95.0), std::invalid_argument);
  try {
    centralRange(z, 100.0);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("[90, 100)"), std::string::npos) << e.what();
  }
}

TEST(CentralRange, DiscreteSkillsHaveEmptyBounds) {
  EXPECT_EQ(centralRange({{}, {}}, 95.0).dim(), 0);
}

TEST(ParamBounds, UnitMappingIsAffineAndInvertible) {
  ParamBounds b{{-2.0, 0.0}, {2.0, 10.0}};
  EXPECT_EQ(b.fromUnit({-1.0, 1.0}), (std::vector<double>{-2.0, 10.0}));
  EXPECT_EQ(b.fromUnit({0.0, 0.0}), (std::vector<double>{0.0, 5.0}));
  EXPECT_EQ(b.fromUnit({-5.0, 3.0}), (std::vector<double>{-2.0, 10.0}));  // clamped
  const auto u = b.toUnit({1.0, 2.5});
  EXPECT_DOUBLE_EQ(u[0], 0.5);
  EXPECT_DOUBLE_EQ(u[1], -0.5);
  EXPECT_THROW(b.fromUnit({0.0}), std::invalid_argument);
}

}  // namespace
}  // namespace mlps_skills
