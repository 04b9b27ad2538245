// InfoNCE, smoothness, product-of-Gaussians posterior, tanh-Gaussian actor vs the Eigen policy.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <ATen/CPUGeneratorImpl.h>

#include <cmath>
#include <random>

#include "mlps_skills/artifacts/torch_weights.h"
#include "mlps_skills/learning/encoder.h"
#include "mlps_skills/learning/losses.h"
#include "mlps_skills/learning/networks.h"
#include "mlps_skills/runtime/policy_eigen.h"

namespace mlps_skills {
namespace {

TEST(InfoNce, ValueOnConstructedBatchMatchesClosedForm) {
  torch::set_num_threads(1);
  // Two tasks with orthogonal embeddings, W = I: logits = I, so each row's loss is
  // -log(e / (e + 1)) = log(1 + 1/e).
  torch::Tensor z = torch::eye(2);
  torch::Tensor W = torch::eye(2).requires_grad_(true);
  torch::Tensor loss = infoNceBilinear(z, z, W);
  EXPECT_NEAR(loss.item<double>(), std::log(1.0 + std::exp(-1.0)), 1e-6);
  // Mismatched positives (target rows swapped) must score worse.
  torch::Tensor swapped = torch::stack({z[1], z[0]});
  EXPECT_GT(infoNceBilinear(z, swapped, torch::eye(2)).item<double>(), loss.item<double>() + 0.5);
}

TEST(InfoNce, GradientRaisesPositiveAndLowersNegativeScores) {
  torch::Tensor z = torch::eye(2);
  torch::Tensor W = torch::eye(2).requires_grad_(true);
  infoNceBilinear(z, z, W).backward();
  torch::Tensor g = W.grad();
  // Gradient descent (W -= lr g) must raise the diagonal (positive pair) scores and lower the
  // off-diagonal (negative pair) ones.
  EXPECT_LT(g[0][0].item<double>(), 0.0);
  EXPECT_LT(g[1][1].item<double>(), 0.0);
  EXPECT_GT(g[0][1].item<double>(), 0.0);
  EXPECT_GT(g[1][0].item<double>(), 0.0);
  // The target side is a constant (EMA encoder): no gradient flows into it.
  torch::Tensor zt = torch::eye(2).requires_grad_(true);
  torch::Tensor za = torch::eye(2).requires_grad_(true);
  infoNceBilinear(za, zt, torch::eye(2)).backward();
  EXPECT_TRUE(za.grad().defined());
  EXPECT_FALSE(zt.grad().defined());
}

TEST(Smoothness, ZeroWhenLatentDistancesEqualScaledDtwAndPullsTowardIt) {
  torch::Tensor z = torch::tensor({{0.0f, 0.0f}, {3.0f, 4.0f}});  // ||z0 - z1|| = 5
  Eigen::MatrixXd d(2, 2);
  d << 0, 10, 10, 0;
  EXPECT_NEAR(smoothnessLoss(z, z, d, 0.5).item<double>(), 0.0, 1e-6);
  // Latent points too close for the trajectory distance: the loss is (1 - 5)^2 and descent
  // pushes them apart.
  torch::Tensor zc = torch::tensor({{0.0f, 0.0f}, {0.6f, 0.8f}}).requires_grad_(true);
  torch::Tensor l = smoothnessLoss(zc, zc.detach(), d, 0.5);
  EXPECT_NEAR(l.item<double>(), 16.0, 1e-4);
  l.backward();
  EXPECT_GT(zc.grad()[0][0].item<double>(), 0.0);  // z0 moves to -x, away from z1
  EXPECT_LT(zc.grad()[1][1].item<double>(), 0.0);  // z1 moves to +y, away from z0
  EXPECT_THROW(smoothnessLoss(z, z, Eigen::MatrixXd::Zero(3, 3), 0.5), std::invalid_argument);
}

TEST(Smoothness, DtwMatrixIsSymmetricAndMeanNormalised) {
  Eigen::MatrixXd a(3, 1), b(3, 1);
  a << 0, 0, 0;
  b << 1, 1, 1;
  Eigen::MatrixXd s = dtwMatrix({a, b}, DtwNormalization::Sum);
  Eigen::MatrixXd m = dtwMatrix({a, b}, DtwNormalization::Mean);
  EXPECT_DOUBLE_EQ(s(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(s(0, 1), s(1, 0));
  EXPECT_NEAR(s(0, 1), 3.0, 1e-12);  // three unit cells on the diagonal path
  EXPECT_NEAR(m(0, 1), 3.0 / 6.0, 1e-12);
}

TEST(ProductOfGaussians, PosteriorEqualsClosedForm) {
  // Two 1-D factors N(1, 1), N(3, 3): precision 1 + 1/3, var 0.75, mu = 0.75 (1/1 + 3/3) = 1.5.
  torch::Tensor mus = torch::tensor({1.0f, 3.0f}).reshape({1, 2, 1});
  torch::Tensor vars = torch::tensor({1.0f, 3.0f}).reshape({1, 2, 1});
  Posterior p = productOfGaussians(mus, vars);
  EXPECT_NEAR(p.var.item<double>(), 0.75, 1e-6);
  EXPECT_NEAR(p.mu.item<double>(), 1.5, 1e-6);
  // Random factors, several tasks and dims, against a double-precision loop.
  torch::manual_seed(3);
  torch::Tensor m = torch::randn({3, 7, 4});
  torch::Tensor v = torch::rand({3, 7, 4}) + 0.1;
  Posterior q = productOfGaussians(m, v);
  for (int t = 0; t < 3; ++t)
    for (int k = 0; k < 4; ++k) {
      double prec = 0, wsum = 0;
      for (int n = 0; n < 7; ++n) {
        prec += 1.0 / v[t][n][k].item<double>();
        wsum += m[t][n][k].item<double>() / v[t][n][k].item<double>();
      }
      EXPECT_NEAR(q.var[t][k].item<double>(), 1.0 / prec, 1e-5);
      EXPECT_NEAR(q.mu[t][k].item<double>(), wsum / prec, 1e-4);
    }
  // KL(N(mu, var) || N(0, 1)) = 0.5 (var + mu^2 - 1 - log var), summed.
  EXPECT_NEAR(klToStandardNormal(p).item<double>(), 0.5 * (0.75 + 2.25 - 1.0 - std::log(0.75)),
              1e-5);
  EXPECT_NEAR(klToStandardNormal(priorPosterior(2, 3)).item<double>(), 0.0, 1e-7);
}

TEST(ProductOfGaussians, EncoderPosteriorSharpensWithMoreContext) {
  torch::manual_seed(0);
  ProductOfGaussiansEncoderImpl enc(5, 2, {16, 16});
  torch::Tensor ctx = torch::randn({1, 50, 5});
  Posterior few = enc.encode(ctx.narrow(1, 0, 5));
  Posterior many = enc.encode(ctx);
  EXPECT_TRUE((many.var < few.var).all().item<bool>());
}

TEST(MeanPoolEncoder, PosteriorIgnoresOrderAndContextSize) {
  torch::manual_seed(0);
  MeanPoolEncoderImpl enc(5, 2, {16, 16});
  torch::Tensor ctx = torch::randn({3, 40, 5});
  Posterior p = enc.encode(ctx);
  EXPECT_EQ(p.mu.sizes(), (std::vector<int64_t>{3, 2}));
  EXPECT_TRUE((p.var > 0).all().item<bool>());
  // The same transitions shuffled, or each repeated 4 times, give the same posterior: meta-test
  // contexts (whole episodes) are larger than the training batches.
  Posterior shuffled = enc.encode(ctx.index_select(1, torch::randperm(40)));
  Posterior repeated = enc.encode(ctx.repeat({1, 4, 1}));
  EXPECT_TRUE(torch::allclose(shuffled.mu, p.mu, 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(repeated.mu, p.mu, 1e-5, 1e-6));
  EXPECT_TRUE(torch::allclose(repeated.var, p.var, 1e-5, 1e-6));
  EXPECT_GT((p.mu[0] - p.mu[1]).abs().sum().item<double>(), 1e-6);
  EXPECT_THROW(MeanPoolEncoderImpl(5, 2, {}), std::invalid_argument);
}

TEST(SequentialEncoder, OutputShapeAndCausalPooling) {
  torch::manual_seed(0);
  SequentialEncoderImpl enc(5, 3, 8, 3);
  Posterior p = enc.encode(torch::randn({4, 32, 5}));
  EXPECT_EQ(p.mu.sizes(), (std::vector<int64_t>{4, 3}));
  EXPECT_TRUE((p.var > 0).all().item<bool>());
  // Different trajectories give different posteriors.
  EXPECT_GT((p.mu[0] - p.mu[1]).abs().sum().item<double>(), 1e-6);
}

TEST(TanhGaussianActor, ExportedWeightsGiveTheSameActionsInEigen) {
  torch::manual_seed(1);
  TanhGaussianActor actor(9, 2, 2, std::vector<int>{32, 32});
  // Non-trivial heads and normaliser so the comparison is meaningful.
  {
    torch::NoGradGuard ng;
    actor->mean->weight.normal_(0, 0.5);
    actor->log_std->weight.normal_(0, 0.5);
  }
  actor->setNormalizer(torch::randn({9}), torch::rand({9}) + 0.5);
  WeightFile w;
  exportModule(*actor, "actor.", w);
  EXPECT_TRUE(w.has("actor.trunk.0.weight"));
  EXPECT_TRUE(w.has("actor.trunk.1.bias"));
  EXPECT_TRUE(w.has("actor.obs_std"));
  EigenTanhGaussianPolicy pol(w);
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(0);
  std::mt19937_64 rng(0);
  for (int i = 0; i < 5; ++i) {
    torch::Tensor obs = torch::randn({1, 9}) * 3, z = torch::randn({1, 2});
    torch::NoGradGuard ng;
    ActorOutput o = actor->forward(obs, z, true, gen);
    Eigen::VectorXf ov = Eigen::Map<Eigen::VectorXf>(obs.data_ptr<float>(), 9);
    Eigen::VectorXf zv = Eigen::Map<Eigen::VectorXf>(z.data_ptr<float>(), 2);
    const Eigen::VectorXf& a = pol.act(ov, zv, true, rng);
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(a[k], o.action[0][k].item<float>(), 1e-5);
  }
  // Round trip into a fresh module.
  TanhGaussianActor other(9, 2, 2, std::vector<int>{32, 32});
  importModule(*other, "actor.", w);
  EXPECT_TRUE(torch::equal(other->mean->weight, actor->mean->weight));
  EXPECT_TRUE(torch::equal(other->obs_mean, actor->obs_mean));
  TanhGaussianActor wrong(9, 2, 2, std::vector<int>{16, 16});
  EXPECT_THROW(importModule(*wrong, "actor.", w), WeightFileError);
}

TEST(TanhGaussianActor, LogProbMatchesChangeOfVariables) {
  torch::manual_seed(2);
  TanhGaussianActor actor(4, 0, 1, std::vector<int>{8});
  at::Generator gen = at::make_generator<at::CPUGeneratorImpl>(5);
  ActorOutput o = actor->forward(torch::randn({6, 4}), torch::Tensor(), false, gen);
  for (int i = 0; i < 6; ++i) {
    double u = o.pre_tanh[i][0].item<double>(), m = o.mean[i][0].item<double>();
    double s = std::exp(o.log_std[i][0].item<double>());
    double ref = -0.5 * std::pow((u - m) / s, 2) - std::log(s) - 0.5 * std::log(2 * M_PI) -
                 std::log(1 - std::pow(std::tanh(u), 2));
    EXPECT_NEAR(o.log_prob[i][0].item<double>(), ref, 1e-4);
  }
}

}  // namespace
}  // namespace mlps_skills
