#include <ATen/CPUGeneratorImpl.h>
#include <gtest/gtest.h>

#include "mlps_hps/gumbel.h"

namespace mlps_hps {
namespace {

TEST(GumbelSoftmax, HardSamplesFollowTheCategorical) {
  torch::set_num_threads(1);
  at::Generator gen = at::detail::createCPUGenerator(7);
  torch::Tensor logits = torch::tensor({1.0f, 0.0f, -1.0f, 2.0f});
  torch::Tensor p = torch::softmax(logits, -1);
  const int n = 40000;
  for (double tau : {1.0, 0.3}) {  // the hard sample's law does not depend on the temperature
    torch::Tensor y = gumbelSoftmax(logits.expand({n, 4}), tau, true, gen);
    // Every row is exactly one-hot.
    EXPECT_TRUE(torch::all(y.sum(-1) == 1.0).item<bool>());
    EXPECT_TRUE(torch::all((y == 0) | (y == 1)).item<bool>());
    torch::Tensor freq = y.mean(0);
    for (int k = 0; k < 4; ++k) {
      const double pk = p[k].item<double>();
      const double sd = std::sqrt(pk * (1 - pk) / n);
      EXPECT_NEAR(freq[k].item<double>(), pk, 5 * sd) << "k " << k << " tau " << tau;
    }
  }
}

TEST(GumbelSoftmax, StraightThroughGradientIsTheSoftSamplesGradient) {
  torch::Tensor logits = torch::tensor({{0.5f, -0.2f, 0.1f}}).requires_grad_(true);
  torch::Tensor w = torch::tensor({{1.0f, -2.0f, 3.0f}});
  at::Generator g1 = at::detail::createCPUGenerator(3), g2 = at::detail::createCPUGenerator(3);
  torch::Tensor hard = gumbelSoftmax(logits, 0.5, true, g1);
  (hard * w).sum().backward();
  torch::Tensor g_hard = logits.grad().clone();
  logits.grad().zero_();
  torch::Tensor soft = gumbelSoftmax(logits, 0.5, false, g2);  // same noise
  (soft * w).sum().backward();
  EXPECT_TRUE(torch::allclose(g_hard, logits.grad())) << g_hard << logits.grad();
  EXPECT_GT(g_hard.abs().sum().item<double>(), 1e-4);  // a real gradient, not zero
  // Forward value: the one-hot of the soft sample's argmax.
  EXPECT_EQ(hard.argmax(-1).item<int64_t>(), soft.argmax(-1).item<int64_t>());
  EXPECT_DOUBLE_EQ(hard.sum().item<double>(), 1.0);
}

TEST(GumbelSoftmax, LowTemperatureSoftSamplesAreNearlyOneHot) {
  at::Generator gen = at::detail::createCPUGenerator(1);
  torch::Tensor logits = torch::zeros({2000, 3});
  const double hot_cold = gumbelSoftmax(logits, 0.05, false, gen).amax(-1).mean().item<double>();
  const double hot_warm = gumbelSoftmax(logits, 5.0, false, gen).amax(-1).mean().item<double>();
  EXPECT_GT(hot_cold, 0.95);
  EXPECT_LT(hot_warm, 0.5);
}

}  // namespace
}  // namespace mlps_hps
