// Inference-only tanh-Gaussian actor on Eigen, loaded from the trainer's exported weights. This is
// the path paid at every environment step (collection, skill servers): libtorch's per-op dispatch
// costs ~30 us per action at these sizes, this takes a few.
//
// Expected tensors (prefix "actor." by default; Linear weights are [out, in] as in torch):
//   trunk.<i>.weight / trunk.<i>.bias   hidden Linear layers, ReLU after each, in index order
//   mean.weight / mean.bias             [act, hidden]
//   log_std.weight / log_std.bias       [act, hidden], clamped to [-20, 2]
//   obs_mean / obs_std                  [obs] buffers; input x = [(obs - obs_mean) / obs_std, z]
#pragma once

#include <Eigen/Core>

#include <random>
#include <string>
#include <vector>

#include "mlps_skills/artifacts/weights.h"

namespace mlps_skills {

class EigenTanhGaussianPolicy {
 public:
  static constexpr float kLogStdMin = -20.0f;
  static constexpr float kLogStdMax = 2.0f;
  using RowMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  // Throws WeightFileError naming the missing tensor or the inconsistent shape.
  explicit EigenTanhGaussianPolicy(const WeightFile& weights, const std::string& prefix = "actor.");

  int obsDim() const { return obs_dim_; }
  int zDim() const { return z_dim_; }
  int actionDim() const { return act_dim_; }
  // What the env receives is actionScale() * act(...): the optional tensor
  // "<prefix>action_scale" (shape [1], in (0, 1]); 1 when absent (artifacts before it).
  float actionScale() const { return action_scale_; }
  int numHidden() const { return static_cast<int>(layers_.size()); }

  // Deterministic: tanh(mean). Stochastic: tanh(mean + exp(log_std) * eps), eps ~ N(0, I) drawn
  // from `rng` (a fresh std::normal_distribution per call, so the result depends only on the rng
  // state). Returns a view of an internal buffer, valid until the next call; no allocation.
  // obs has obsDim() entries (the policy inputs, in layout order), z has zDim().
  const Eigen::VectorXf& act(const float* obs, const float* z, bool deterministic,
                             std::mt19937_64& rng);
  const Eigen::VectorXf& act(const double* obs, const double* z, bool deterministic,
                             std::mt19937_64& rng);
  const Eigen::VectorXf& act(const Eigen::VectorXf& obs, const Eigen::VectorXf& z,
                             bool deterministic, std::mt19937_64& rng);
  // Uses the portable Eigen kernel even on an AVX2+FMA CPU (tests compare the two; results differ
  // only by float rounding).
  void useGenericKernel() { avx2_ = false; }
  bool usesAvx2() const { return avx2_; }
  // Pre-tanh mean and clamped log_std of the last call (for tests and diagnostics).
  const Eigen::VectorXf& lastMean() const { return mean_; }
  const Eigen::VectorXf& lastLogStd() const { return log_std_; }

 private:
  // Linear layer with rows padded to a multiple of 8 floats (zeros), so the AVX2 kernel needs no
  // tail handling; padded input entries are kept at zero.
  struct Layer {
    int out = 0, in = 0, in_pad = 0;
    std::vector<float> w;  // [out, in_pad] row-major
    std::vector<float> b;  // [out]
  };
  static Layer pack(const RowMatrix& w, const Eigen::VectorXf& b);
  void linear(const Layer& l, const float* x, float* y) const;
  const Eigen::VectorXf& forward(bool deterministic, std::mt19937_64& rng);

  int obs_dim_ = 0, z_dim_ = 0, act_dim_ = 0;
  bool avx2_ = false;  // CPU has AVX2 + FMA (checked once; the Eigen path is the fallback)
  std::vector<Layer> layers_;
  Layer head_;  // mean and log_std stacked: rows [0, act) mean, [act, 2 act) log_std
  Eigen::VectorXf obs_mean_, obs_inv_std_;
  float action_scale_ = 1.0f;
  std::vector<float> x_;               // padded input
  std::vector<std::vector<float>> h_;  // padded hidden activations
  std::vector<float> head_out_;
  Eigen::VectorXf mean_, log_std_, action_;
};

// Records the env-side action scale (see actionScale()) in `w`; a scale of 1 writes nothing, so
// the weights of every skill trained without it stay as they were.
void setActionScale(WeightFile& w, double scale, const std::string& prefix = "actor.");

}  // namespace mlps_skills
