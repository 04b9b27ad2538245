// The Eigen inference path against the libtorch actor the trainer uses: same exported weights,
// same outputs (the contract that makes skill servers run what training learned).
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <unistd.h>

#include "mlps_skills/artifacts/torch_weights.h"
#include "mlps_skills/learning/networks.h"
#include "mlps_skills/runtime/policy_eigen.h"

namespace mlps_skills {
namespace {

void expectSameAsTorch(int obs, int z, int act, const std::vector<int>& hidden, bool generic) {
  torch::set_num_threads(1);
  torch::manual_seed(17);
  TanhGaussianActor actor(obs, z, act, hidden);
  actor->setNormalizer(torch::randn({obs}), torch::rand({obs}) + 0.5);
  WeightFile w;
  exportModule(*actor, "actor.", w);
  // Through the file format too, as a skill server would load it.
  const std::string path = "/tmp/mlps_policy_torch_" + std::to_string(::getpid()) + ".bin";
  w.save(path);
  EigenTanhGaussianPolicy policy(WeightFile::load(path));
  std::remove(path.c_str());
  if (generic) policy.useGenericKernel();
  ASSERT_EQ(policy.obsDim(), obs);
  ASSERT_EQ(policy.zDim(), z);
  ASSERT_EQ(policy.actionDim(), act);

  torch::NoGradGuard no_grad;
  auto gen = at::detail::createCPUGenerator(1);
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    const torch::Tensor o = torch::randn({1, obs}) * 3.0;
    const torch::Tensor zz = z > 0 ? torch::randn({1, z}) : torch::zeros({1, 0});
    const auto out = actor->forward(o, zz, /*deterministic=*/true, gen);
    const auto& a = policy.act(o.data_ptr<float>(), zz.data_ptr<float>(), true, rng);
    for (int k = 0; k < act; ++k) {
      EXPECT_NEAR(a[k], out.action[0][k].item<float>(), 1e-5) << "trial " << trial << " k " << k;
      EXPECT_NEAR(policy.lastMean()[k], out.mean[0][k].item<float>(), 1e-5);
      EXPECT_NEAR(policy.lastLogStd()[k], out.log_std[0][k].item<float>(), 1e-5);
    }
  }
}

TEST(EigenPolicyVsTorch, PaperSizesMatchWithin1e5) {
  expectSameAsTorch(27, 2, 8, {300, 300}, false);
}
TEST(EigenPolicyVsTorch, GenericKernelMatchesToo) { expectSameAsTorch(27, 2, 8, {300, 300}, true); }
TEST(EigenPolicyVsTorch, DiscreteSkillWithoutZ) {
  expectSameAsTorch(11, 0, 2, {64, 64, 64}, false);
}

}  // namespace
}  // namespace mlps_skills
