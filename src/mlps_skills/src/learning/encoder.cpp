#include "mlps_skills/learning/encoder.h"

#include <stdexcept>

namespace mlps_skills {

Posterior productOfGaussians(const torch::Tensor& mus, const torch::Tensor& vars) {
  torch::Tensor v = torch::clamp(vars, 1e-7);
  torch::Tensor inv = torch::reciprocal(v);
  Posterior p;
  p.var = torch::reciprocal(inv.sum(1));
  p.mu = p.var * (mus * inv).sum(1);
  return p;
}

torch::Tensor samplePosterior(const Posterior& p, at::Generator& gen) {
  torch::Tensor eps = torch::randn(p.mu.sizes(), gen, p.mu.options());
  return p.mu + p.var.sqrt() * eps;
}

torch::Tensor klToStandardNormal(const Posterior& p) {
  return 0.5 * (p.var + p.mu.pow(2) - 1.0 - p.var.log()).sum();
}

Posterior priorPosterior(int tasks, int z_dim) {
  return {torch::zeros({tasks, z_dim}), torch::ones({tasks, z_dim})};
}

ContextEncoderImpl::ContextEncoderImpl(int in_dim, int z_dim) : in_dim_(in_dim), z_dim_(z_dim) {
  in_mean = register_buffer("in_mean", torch::zeros({in_dim}));
  in_std = register_buffer("in_std", torch::ones({in_dim}));
}

void ContextEncoderImpl::setNormalizer(const torch::Tensor& m, const torch::Tensor& s) {
  torch::NoGradGuard ng;
  in_mean.copy_(m);
  in_std.copy_(s);
}

ProductOfGaussiansEncoderImpl::ProductOfGaussiansEncoderImpl(int in_dim, int z_dim,
                                                             const std::vector<int>& hidden)
    : ContextEncoderImpl(in_dim, z_dim) {
  net_ = register_module("net", Mlp(in_dim, hidden, 2 * z_dim));
}

Posterior ProductOfGaussiansEncoderImpl::encode(const torch::Tensor& context) {
  torch::Tensor params = net_->forward(normalize(context));  // [T, N, 2z]
  torch::Tensor mus = params.narrow(-1, 0, z_dim_);
  torch::Tensor vars = torch::softplus(params.narrow(-1, z_dim_, z_dim_));
  return productOfGaussians(mus, vars);
}

SequentialEncoderImpl::SequentialEncoderImpl(int in_dim, int z_dim, int channels, int layers)
    : ContextEncoderImpl(in_dim, z_dim) {
  input_ = register_module("input", torch::nn::Linear(in_dim, channels));
  convs_ = register_module("convs", torch::nn::ModuleList());
  for (int i = 0; i < layers; ++i) {
    convs_->push_back(
        torch::nn::Conv1d(torch::nn::Conv1dOptions(channels, channels, 2).dilation(1 << i)));
  }
  attention_ = register_module("attention", torch::nn::Linear(channels, 1));
  head_ = register_module("head", torch::nn::Linear(channels, 2 * z_dim));
}

Posterior SequentialEncoderImpl::encode(const torch::Tensor& context) {
  // [T, K, in] -> [T, C, K] for the convolutions.
  torch::Tensor h = torch::relu(input_->forward(normalize(context))).transpose(1, 2);
  int d = 1;
  for (const auto& m : *convs_) {
    // Causal: left-pad by the dilation so output t sees inputs t - d and t only.
    torch::Tensor x = torch::constant_pad_nd(h, {d, 0});
    h = h + torch::relu(m->as<torch::nn::Conv1d>()->forward(x));
    d *= 2;
  }
  h = h.transpose(1, 2);                                        // [T, K, C]
  torch::Tensor w = torch::softmax(attention_->forward(h), 1);  // [T, K, 1] soft attention
  torch::Tensor pooled = (w * h).sum(1);                        // [T, C]
  torch::Tensor out = head_->forward(pooled);
  return {out.narrow(-1, 0, z_dim_), torch::softplus(out.narrow(-1, z_dim_, z_dim_)) + 1e-7};
}

MeanPoolEncoderImpl::MeanPoolEncoderImpl(int in_dim, int z_dim, const std::vector<int>& hidden)
    : ContextEncoderImpl(in_dim, z_dim) {
  if (hidden.empty()) throw std::invalid_argument("mean encoder: needs at least one hidden width");
  const int width = hidden.back();
  features_ = register_module(
      "features", Mlp(in_dim, std::vector<int>(hidden.begin(), hidden.end() - 1), width));
  head_ = register_module("head", Mlp(width, std::vector<int>{width}, 2 * z_dim));
}

Posterior MeanPoolEncoderImpl::encode(const torch::Tensor& context) {
  torch::Tensor pooled = torch::relu(features_->forward(normalize(context))).mean(1);  // [T, W]
  torch::Tensor out = head_->forward(pooled);
  return {out.narrow(-1, 0, z_dim_), torch::softplus(out.narrow(-1, z_dim_, z_dim_)) + 1e-7};
}

std::shared_ptr<ContextEncoderImpl> makeEncoder(const EncoderSpec& s) {
  std::shared_ptr<ContextEncoderImpl> e;
  if (s.type == "product")
    e = std::make_shared<ProductOfGaussiansEncoderImpl>(s.in_dim, s.z_dim, s.hidden);
  else if (s.type == "sequential")
    e = std::make_shared<SequentialEncoderImpl>(s.in_dim, s.z_dim, s.channels, s.layers);
  else if (s.type == "mean")
    e = std::make_shared<MeanPoolEncoderImpl>(s.in_dim, s.z_dim, s.hidden);
  else
    throw std::invalid_argument("unknown encoder type '" + s.type +
                                "'; valid choices: product, sequential, mean");
  e->setInputClip(s.clip);
  return e;
}

}  // namespace mlps_skills
