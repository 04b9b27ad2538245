// The post-training smoothness measure of mlps_eval --smoothness (embedding_smoothness.h).
#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

#include "mlps_skills/analysis/embedding_smoothness.h"

namespace mlps_skills {
namespace {

// A hand resting at (x, 0) for 40 steps: the DTW of two such trajectories (mean normalisation)
// is |x_a - x_b| / 2.
Eigen::MatrixXd restAt(double x) {
  Eigen::MatrixXd t = Eigen::MatrixXd::Zero(40, 2);
  t.col(0).setConstant(x);
  return t;
}

struct Tasks {
  std::vector<std::vector<double>> z;
  std::vector<Eigen::MatrixXd> trajs;
};

// Task i ends at x_i; its latent is scale * x_{order[i]}.
Tasks tasks(const std::vector<int>& order, double scale) {
  const std::vector<double> x = {-0.3, -0.1, 0.0, 0.15, 0.4};
  Tasks t;
  for (size_t i = 0; i < x.size(); ++i) {
    t.z.push_back({scale * x[static_cast<size_t>(order[i])], 0.0});
    t.trajs.push_back(restAt(x[i]));
  }
  return t;
}

TEST(EmbeddingSmoothness, ALatentThatMatchesKappaTimesDtwHasNoLoss) {
  const Tasks t = tasks({0, 1, 2, 3, 4}, 3.0);  // |dz| = 3 |dx| = 6 DTW
  const EmbeddingSmoothness r = embeddingSmoothness(t.z, t.trajs, DistanceSettings{}, 6.0);
  EXPECT_EQ(r.pairs, 10);
  EXPECT_NEAR(r.loss, 0.0, 1e-9);
  EXPECT_NEAR(r.normalized_loss, 0.0, 1e-9);
  // With the wrong kappa the training loss is large; the normalised one does not care.
  const EmbeddingSmoothness k = embeddingSmoothness(t.z, t.trajs, DistanceSettings{}, 0.5);
  EXPECT_GT(k.loss, 0.1);
  EXPECT_NEAR(k.normalized_loss, 0.0, 1e-9);
}

TEST(EmbeddingSmoothness, TheNormalisedLossIgnoresTheLatentScaleAndSeesDisorder) {
  const Tasks small = tasks({4, 0, 3, 1, 2}, 1.0), large = tasks({4, 0, 3, 1, 2}, 50.0);
  const EmbeddingSmoothness a = embeddingSmoothness(small.z, small.trajs, DistanceSettings{}, 0.5);
  const EmbeddingSmoothness b = embeddingSmoothness(large.z, large.trajs, DistanceSettings{}, 0.5);
  EXPECT_NEAR(a.normalized_loss, b.normalized_loss, 1e-9);
  EXPECT_GT(b.loss, 100 * a.loss);  // the raw loss grows with the scale of z
  // Shuffled latents: far from proportional.
  EXPECT_GT(a.normalized_loss, 0.3);
}

TEST(EmbeddingSmoothness, RefusesTooFewTasksMismatchesAndAllEqualLatents) {
  const Tasks t = tasks({0, 1, 2, 3, 4}, 1.0);
  const DistanceSettings s;
  EXPECT_THROW(embeddingSmoothness({t.z[0]}, {t.trajs[0]}, s, 0.5), std::invalid_argument);
  EXPECT_THROW(embeddingSmoothness(t.z, {t.trajs[0], t.trajs[1]}, s, 0.5), std::invalid_argument);
  std::vector<std::vector<double>> ragged = t.z;
  ragged[3] = {1.0};
  EXPECT_THROW(embeddingSmoothness(ragged, t.trajs, s, 0.5), std::invalid_argument);
  const std::vector<std::vector<double>> same(5, {0.2, 0.2});
  EXPECT_THROW(embeddingSmoothness(same, t.trajs, s, 0.5), std::invalid_argument);
}

}  // namespace
}  // namespace mlps_skills
