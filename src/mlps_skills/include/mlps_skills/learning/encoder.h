// Context encoders phi(z | context) of MLPS (Sec. 3.1, App. A.1): (a) PEARL's product of
// independent Gaussian factors over context transitions, (b) the sequential encoder of
// Algorithm 2 (temporal convolution + soft attention over a whole, resampled trajectory), and
// (c, ours) a mean-pooling set encoder usable in place of (a) with Algorithm 1.
// All output a diagonal Gaussian posterior per task; z is drawn with the reparameterisation trick.
#pragma once

#include <torch/torch.h>

#include <memory>
#include <string>
#include <vector>

#include "mlps_skills/learning/networks.h"

namespace mlps_skills {

// Diagonal Gaussians, one row per task: [T, z_dim].
struct Posterior {
  torch::Tensor mu, var;
};

// Closed-form product of Gaussian factors along dim 1: mus, vars [T, N, z] -> [T, z].
// var = 1 / sum(1 / var_n), mu = var * sum(mu_n / var_n); factor variances clamped at 1e-7
// as PEARL does, so a confident factor cannot produce inf.
Posterior productOfGaussians(const torch::Tensor& mus, const torch::Tensor& vars);
// mu + sqrt(var) * eps with eps from `gen`.
torch::Tensor samplePosterior(const Posterior& p, at::Generator& gen);
// sum over tasks and dims of KL(N(mu, var) || N(0, I)).
torch::Tensor klToStandardNormal(const Posterior& p);
// The prior N(0, I) for `tasks` rows.
Posterior priorPosterior(int tasks, int z_dim);

class ContextEncoderImpl : public torch::nn::Module {
 public:
  ~ContextEncoderImpl() override = default;
  // context: [T, N, in_dim] (T tasks, N transitions or N resampled time steps).
  virtual Posterior encode(const torch::Tensor& context) = 0;
  int inputDim() const { return in_dim_; }
  int zDim() const { return z_dim_; }
  // Input normalisation (registered buffers in_mean, in_std), set from the initial data.
  void setNormalizer(const torch::Tensor& mean, const torch::Tensor& std);
  // Normalised inputs are clamped to +-clip (0: not clamped), so a rare bonus reward cannot
  // dominate a product of factors.
  void setInputClip(double clip) { in_clip_ = clip; }

 protected:
  ContextEncoderImpl(int in_dim, int z_dim);
  torch::Tensor normalize(const torch::Tensor& x) const {
    torch::Tensor n = (x - in_mean) / in_std;
    return in_clip_ > 0.0 ? torch::clamp(n, -in_clip_, in_clip_) : n;
  }
  torch::Tensor in_mean, in_std;
  int in_dim_, z_dim_;
  double in_clip_ = 0.0;
};

// (a) An MLP maps each transition to (mu_n, softplus -> var_n); the posterior is their product.
class ProductOfGaussiansEncoderImpl : public ContextEncoderImpl {
 public:
  ProductOfGaussiansEncoderImpl(int in_dim, int z_dim, const std::vector<int>& hidden);
  Posterior encode(const torch::Tensor& context) override;

 private:
  Mlp net_{nullptr};
};

// (b) Input projection, `layers` causal dilated temporal convolutions (kernel 2, dilation 2^i,
// residual), then soft attention pooling over time and a head to (mu, softplus -> var).
class SequentialEncoderImpl : public ContextEncoderImpl {
 public:
  SequentialEncoderImpl(int in_dim, int z_dim, int channels, int layers);
  Posterior encode(const torch::Tensor& context) override;

 private:
  torch::nn::Linear input_{nullptr};
  torch::nn::ModuleList convs_{nullptr};
  torch::nn::Linear attention_{nullptr}, head_{nullptr};
};

// (c) Deep-sets aggregation: an MLP maps each transition to features, their mean over the
// context goes through a head to (mu, softplus -> var). Unlike (a), the head can combine
// transitions non-linearly: on the doorway a transition moving straight ahead tells how far
// the door is but not on which side, a product of Gaussian factors can only average the two
// mirror images, a head on pooled features can intersect them. The mean (not the sum) keeps
// the posterior independent of the context size (64 transitions in training, whole episodes
// in meta-test).
class MeanPoolEncoderImpl : public ContextEncoderImpl {
 public:
  // hidden: per-transition layers, the last one is the pooled feature width (>= 1 entry).
  MeanPoolEncoderImpl(int in_dim, int z_dim, const std::vector<int>& hidden);
  Posterior encode(const torch::Tensor& context) override;

 private:
  Mlp features_{nullptr}, head_{nullptr};
};

struct EncoderSpec {
  std::string type = "product";  // product | sequential | mean
  int in_dim = 0;
  int z_dim = 0;
  std::vector<int> hidden{400, 400, 400};  // product and mean encoders
  int channels = 64;                       // sequential encoder
  int layers = 4;
  double clip = 0.0;  // clamp of the normalised input (0: none); from the config, not a buffer
};

std::shared_ptr<ContextEncoderImpl> makeEncoder(const EncoderSpec& spec);

}  // namespace mlps_skills
