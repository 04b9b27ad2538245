#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mlps_skills/runtime/policy_eigen.h"

namespace mlps_skills {
namespace {

// Random actor weights with the exported names; Linear weights are [out, in].
WeightFile randomActor(int obs, int z, std::vector<int> hidden, int act, unsigned seed,
                       int index_step = 1) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> n(0.0f, 1.0f);
  WeightFile w;
  auto fill = [&](const std::string& name, std::vector<int64_t> shape, float scale) {
    int64_t k = 1;
    for (auto d : shape) k *= d;
    std::vector<float> v(static_cast<size_t>(k));
    for (auto& x : v) x = scale * n(rng);
    w.set(name, shape, v);
  };
  int in = obs + z;
  for (size_t i = 0; i < hidden.size(); ++i) {
    const std::string p = "actor.trunk." + std::to_string(i * index_step);
    fill(p + ".weight", {hidden[i], in}, 1.0f / std::sqrt(float(in)));
    fill(p + ".bias", {hidden[i]}, 0.1f);
    in = hidden[i];
  }
  fill("actor.mean.weight", {act, in}, 1.0f / std::sqrt(float(in)));
  fill("actor.mean.bias", {act}, 0.1f);
  fill("actor.log_std.weight", {act, in}, 3.0f / std::sqrt(float(in)));  // exercises the clamp
  fill("actor.log_std.bias", {act}, 0.1f);
  fill("actor.obs_mean", {obs}, 1.0f);
  std::vector<float> sd(static_cast<size_t>(obs));
  for (auto& s : sd) s = 0.5f + std::abs(n(rng));
  w.set("actor.obs_std", {obs}, sd);
  return w;
}

// Reference: the same network as plain double loops over the raw tensors.
struct Reference {
  std::vector<double> mean, log_std;
};
Reference reference(const WeightFile& w, const std::vector<double>& obs,
                    const std::vector<double>& z, int layers, int index_step = 1) {
  std::vector<double> x;
  const auto& om = w.get("actor.obs_mean").data;
  const auto& os = w.get("actor.obs_std").data;
  for (size_t i = 0; i < obs.size(); ++i) x.push_back((obs[i] - om[i]) / os[i]);
  x.insert(x.end(), z.begin(), z.end());
  auto lin = [&](const std::string& p, const std::vector<double>& in, bool relu) {
    const auto& W = w.get(p + ".weight");
    const auto& b = w.get(p + ".bias").data;
    std::vector<double> out(static_cast<size_t>(W.shape[0]));
    for (int64_t r = 0; r < W.shape[0]; ++r) {
      double s = b[r];
      for (int64_t c = 0; c < W.shape[1]; ++c) s += double(W.data[r * W.shape[1] + c]) * in[c];
      out[r] = relu ? std::max(0.0, s) : s;
    }
    return out;
  };
  for (int i = 0; i < layers; ++i)
    x = lin("actor.trunk." + std::to_string(i * index_step), x, true);
  Reference r{lin("actor.mean", x, false), lin("actor.log_std", x, false)};
  for (auto& l : r.log_std) l = std::min(2.0, std::max(-20.0, l));
  return r;
}

std::vector<double> randomVec(int n, std::mt19937_64& rng) {
  std::normal_distribution<double> d(0.0, 2.0);
  std::vector<double> v(static_cast<size_t>(n));
  for (auto& x : v) x = d(rng);
  return v;
}

TEST(EigenPolicy, InfersDimsFromTheWeights) {
  EigenTanhGaussianPolicy p(randomActor(27, 2, {300, 300}, 2, 1));
  EXPECT_EQ(p.obsDim(), 27);
  EXPECT_EQ(p.zDim(), 2);
  EXPECT_EQ(p.actionDim(), 2);
  EXPECT_EQ(p.numHidden(), 2);
}

TEST(EigenPolicy, DeterministicActionEqualsPlainLoopReference) {
  const auto w = randomActor(7, 3, {16, 12}, 4, 2);
  EigenTanhGaussianPolicy p(w);
  std::mt19937_64 rng(3), data(4);
  for (int trial = 0; trial < 20; ++trial) {
    const auto obs = randomVec(7, data), z = randomVec(3, data);
    const auto ref = reference(w, obs, z, 2);
    const auto& a = p.act(obs.data(), z.data(), true, rng);
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(a[k], std::tanh(ref.mean[k]), 1e-5);
      EXPECT_NEAR(p.lastMean()[k], ref.mean[k], 1e-4 * (1 + std::abs(ref.mean[k])));
      EXPECT_NEAR(p.lastLogStd()[k], ref.log_std[k], 1e-4 * (1 + std::abs(ref.log_std[k])));
    }
  }
}

TEST(EigenPolicy, StochasticActionUsesTheRngNoiseAndClampedStd) {
  const auto w = randomActor(5, 2, {10}, 3, 5);
  EigenTanhGaussianPolicy p(w);
  std::mt19937_64 data(6);
  bool saw_clamp = false;
  for (int trial = 0; trial < 50; ++trial) {
    const auto obs = randomVec(5, data), z = randomVec(2, data);
    const auto ref = reference(w, obs, z, 1);
    std::mt19937_64 rng(100 + trial), copy(100 + trial);
    const Eigen::VectorXf a = p.act(obs.data(), z.data(), false, rng);
    std::normal_distribution<float> eps(0.0f, 1.0f);
    for (int k = 0; k < 3; ++k) {
      const double e = eps(copy);
      EXPECT_NEAR(a[k], std::tanh(ref.mean[k] + std::exp(ref.log_std[k]) * e), 2e-5);
      if (ref.log_std[k] == 2.0 || ref.log_std[k] == -20.0) saw_clamp = true;
    }
    // Same rng state -> same sample; the policy keeps no hidden noise state between calls.
    std::mt19937_64 again(100 + trial);
    EXPECT_EQ(p.act(obs.data(), z.data(), false, again), a);
  }
  EXPECT_TRUE(saw_clamp) << "test weights should drive log_std into the clamp";
}

TEST(EigenPolicy, AcceptsSequentialIndicesWithGaps) {
  // torch::nn::Sequential with ReLU modules names Linear layers 0, 2, 4.
  const auto w = randomActor(4, 1, {8, 8, 8}, 2, 7, 2);
  EigenTanhGaussianPolicy p(w);
  EXPECT_EQ(p.numHidden(), 3);
  std::mt19937_64 rng(1), data(2);
  const auto obs = randomVec(4, data), z = randomVec(1, data);
  const auto ref = reference(w, obs, z, 3, 2);
  const auto& a = p.act(obs.data(), z.data(), true, rng);
  EXPECT_NEAR(a[0], std::tanh(ref.mean[0]), 1e-5);
}

TEST(EigenPolicy, ZeroDimZForDiscreteSkills) {
  const auto w = randomActor(6, 0, {8}, 2, 8);
  EigenTanhGaussianPolicy p(w);
  EXPECT_EQ(p.zDim(), 0);
  std::mt19937_64 rng(1), data(2);
  const auto obs = randomVec(6, data);
  const auto ref = reference(w, obs, {}, 1);
  EXPECT_NEAR(p.act(obs.data(), static_cast<const double*>(nullptr), true, rng)[1],
              std::tanh(ref.mean[1]), 1e-5);
}

TEST(EigenPolicy, RejectsInconsistentWeightsNamingTheTensor) {
  auto expectError = [](const WeightFile& w, const std::string& needle) {
    try {
      EigenTanhGaussianPolicy p(w);
      ADD_FAILURE() << "no error, expected one mentioning " << needle;
    } catch (const WeightFileError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  auto w = randomActor(5, 2, {10, 10}, 3, 9);
  auto bad = w;
  bad.erase("actor.log_std.bias");
  expectError(bad, "actor.log_std.bias");
  bad = w;
  bad.set("actor.trunk.1.weight", {10, 9}, std::vector<float>(90, 0.0f));
  expectError(bad, "actor.trunk.1.weight");
  bad = w;
  bad.set("actor.obs_std", {5}, std::vector<float>{1, 1, 0, 1, 1});
  expectError(bad, "actor.obs_std");
  bad = w;
  bad.set("actor.mean.weight", {2, 10}, std::vector<float>(20, 0.0f));
  expectError(bad, "actor.mean.bias");
  expectError(WeightFile(), "actor.trunk.0.weight");
}

TEST(EigenPolicy, ActionScaleComesFromTheWeightsAndDefaultsToOne) {
  auto w = randomActor(5, 2, {10}, 2, 4);
  EXPECT_FLOAT_EQ(EigenTanhGaussianPolicy(w).actionScale(), 1.0f);
  setActionScale(w, 1.0);
  EXPECT_FALSE(w.has("actor.action_scale")) << "a scale of 1 must leave the weights as they were";
  setActionScale(w, 0.75);
  EXPECT_FLOAT_EQ(EigenTanhGaussianPolicy(w).actionScale(), 0.75f);
  for (float bad : {0.0f, -0.5f, 1.5f}) {
    w.set("actor.action_scale", {1}, std::vector<float>{bad});
    try {
      EigenTanhGaussianPolicy p(w);
      ADD_FAILURE() << "accepted action_scale " << bad;
    } catch (const WeightFileError& e) {
      EXPECT_NE(std::string(e.what()).find("actor.action_scale"), std::string::npos) << e.what();
    }
  }
}

TEST(EigenPolicy, AvxAndGenericKernelsAgree) {
  const auto w = randomActor(27, 2, {300, 300}, 8, 11);
  EigenTanhGaussianPolicy fast(w), generic(w);
  generic.useGenericKernel();
  std::mt19937_64 data(12), r1(13), r2(13);
  for (int trial = 0; trial < 10; ++trial) {
    const auto obs = randomVec(27, data), z = randomVec(2, data);
    const auto ref = reference(w, obs, z, 2);
    const Eigen::VectorXf a = fast.act(obs.data(), z.data(), false, r1);
    const Eigen::VectorXf b = generic.act(obs.data(), z.data(), false, r2);
    for (int k = 0; k < 8; ++k) {
      EXPECT_NEAR(a[k], b[k], 1e-5);
      EXPECT_NEAR(generic.lastMean()[k], ref.mean[k], 1e-4 * (1 + std::abs(ref.mean[k])));
      EXPECT_NEAR(fast.lastMean()[k], ref.mean[k], 1e-4 * (1 + std::abs(ref.mean[k])));
    }
  }
}

TEST(EigenPolicy, EigenOverloadChecksSizes) {
  EigenTanhGaussianPolicy p(randomActor(5, 2, {10}, 3, 10));
  std::mt19937_64 rng(1);
  EXPECT_THROW(p.act(Eigen::VectorXf::Zero(4), Eigen::VectorXf::Zero(2), true, rng),
               std::invalid_argument);
  EXPECT_EQ(p.act(Eigen::VectorXf::Zero(5), Eigen::VectorXf::Zero(2), true, rng).size(), 3);
}

}  // namespace
}  // namespace mlps_skills
