#include "mlps_skills/runtime/policy_eigen.h"

#include <immintrin.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace mlps_skills {
namespace {

int padTo8(int n) { return (n + 7) / 8 * 8; }

__attribute__((target("avx2,fma"))) inline float hsum(__m256 v) {
  __m128 s = _mm_add_ps(_mm256_castps256_ps128(v), _mm256_extractf128_ps(v, 1));
  s = _mm_add_ps(s, _mm_movehl_ps(s, s));
  s = _mm_add_ss(s, _mm_shuffle_ps(s, s, 1));
  return _mm_cvtss_f32(s);
}

// y = W x + b for W [out, in_pad] row-major, four rows at a time with 8-wide FMA accumulators.
// Compiled for AVX2+FMA regardless of the build's -march and only called when the CPU has them.
__attribute__((target("avx2,fma"))) void linearAvx2(const float* w, const float* b, int out,
                                                    int in_pad, const float* x, float* y) {
  int r = 0;
  for (; r + 4 <= out; r += 4) {
    const float* w0 = w + static_cast<size_t>(r) * in_pad;
    __m256 a0 = _mm256_setzero_ps(), a1 = a0, a2 = a0, a3 = a0;
    for (int c = 0; c < in_pad; c += 8) {
      const __m256 xv = _mm256_loadu_ps(x + c);
      a0 = _mm256_fmadd_ps(_mm256_loadu_ps(w0 + c), xv, a0);
      a1 = _mm256_fmadd_ps(_mm256_loadu_ps(w0 + in_pad + c), xv, a1);
      a2 = _mm256_fmadd_ps(_mm256_loadu_ps(w0 + 2 * in_pad + c), xv, a2);
      a3 = _mm256_fmadd_ps(_mm256_loadu_ps(w0 + 3 * in_pad + c), xv, a3);
    }
    y[r] = b[r] + hsum(a0);
    y[r + 1] = b[r + 1] + hsum(a1);
    y[r + 2] = b[r + 2] + hsum(a2);
    y[r + 3] = b[r + 3] + hsum(a3);
  }
  for (; r < out; ++r) {
    const float* wr = w + static_cast<size_t>(r) * in_pad;
    __m256 a = _mm256_setzero_ps();
    for (int c = 0; c < in_pad; c += 8)
      a = _mm256_fmadd_ps(_mm256_loadu_ps(wr + c), _mm256_loadu_ps(x + c), a);
    y[r] = b[r] + hsum(a);
  }
}

using LinearParams = std::pair<EigenTanhGaussianPolicy::RowMatrix, Eigen::VectorXf>;

LinearParams readLinear(const WeightFile& w, const std::string& name, int64_t in) {
  const auto& wt = w.get(name + ".weight");
  if (wt.shape.size() != 2 || (in >= 0 && wt.shape[1] != in))
    throw WeightFileError("weight tensor '" + name + ".weight' has shape " + shapeString(wt.shape) +
                          ", expected [out, " + (in >= 0 ? std::to_string(in) : std::string("in")) +
                          "]");
  const int64_t out = wt.shape[0];
  const auto& bt = w.get(name + ".bias", {out});
  LinearParams l;
  l.first = Eigen::Map<const EigenTanhGaussianPolicy::RowMatrix>(wt.data.data(), out, wt.shape[1]);
  l.second = Eigen::Map<const Eigen::VectorXf>(bt.data.data(), out);
  return l;
}

}  // namespace

EigenTanhGaussianPolicy::EigenTanhGaussianPolicy(const WeightFile& weights,
                                                 const std::string& prefix) {
  // Hidden layers: every trunk.<i>.weight, in numeric index order (torch Sequential names them
  // 0, 1, ... or 0, 2, ... when activations are modules too).
  const std::string trunk = prefix + "trunk.";
  std::map<long, std::string> indices;
  for (const auto& name : weights.names(trunk)) {
    const std::string rest = name.substr(trunk.size());
    const auto dot = rest.find('.');
    if (dot == std::string::npos || rest.substr(dot) != ".weight") continue;
    const std::string idx = rest.substr(0, dot);
    if (idx.empty() || idx.find_first_not_of("0123456789") != std::string::npos)
      throw WeightFileError("weight tensor '" + name + "': trunk layer index '" + idx +
                            "' is not a number");
    indices[std::stol(idx)] = trunk + idx;
  }
  if (indices.empty())
    throw WeightFileError("weight tensor '" + trunk +
                          "0.weight' is missing (no hidden layers "
                          "under '" +
                          trunk + "')");
  const auto& om = weights.get(prefix + "obs_mean");
  if (om.shape.size() != 1)
    throw WeightFileError("weight tensor '" + prefix + "obs_mean' has shape " +
                          shapeString(om.shape) + ", expected [obs]");
  obs_dim_ = static_cast<int>(om.shape[0]);
  const auto& os = weights.get(prefix + "obs_std", {obs_dim_});
  obs_mean_ = Eigen::Map<const Eigen::VectorXf>(om.data.data(), obs_dim_);
  obs_inv_std_.resize(obs_dim_);
  for (int i = 0; i < obs_dim_; ++i) {
    if (!(os.data[i] > 0.0f))
      throw WeightFileError("weight tensor '" + prefix + "obs_std' entry " + std::to_string(i) +
                            " is " + std::to_string(os.data[i]) + "; must be > 0");
    obs_inv_std_[i] = 1.0f / os.data[i];
  }
  int64_t in = -1;
  for (const auto& kv : indices) {
    auto l = readLinear(weights, kv.second, in);
    if (in < 0) {
      if (l.first.cols() < obs_dim_)
        throw WeightFileError("weight tensor '" + kv.second + ".weight' has " +
                              std::to_string(l.first.cols()) + " inputs, fewer than obs_mean's " +
                              std::to_string(obs_dim_));
      z_dim_ = static_cast<int>(l.first.cols()) - obs_dim_;
    }
    in = l.first.rows();
    layers_.push_back(pack(l.first, l.second));
  }
  auto mean = readLinear(weights, prefix + "mean", in);
  act_dim_ = static_cast<int>(mean.first.rows());
  auto log_std = readLinear(weights, prefix + "log_std", in);
  if (log_std.first.rows() != act_dim_)
    throw WeightFileError("weight tensor '" + prefix + "log_std.weight' has " +
                          std::to_string(log_std.first.rows()) + " outputs, '" + prefix +
                          "mean.weight' has " + std::to_string(act_dim_));
  RowMatrix hw(2 * act_dim_, in);
  hw << mean.first, log_std.first;
  Eigen::VectorXf hb(2 * act_dim_);
  hb << mean.second, log_std.second;
  head_ = pack(hw, hb);
  if (weights.has(prefix + "action_scale")) {
    action_scale_ = weights.get(prefix + "action_scale", {1}).data[0];
    if (!(action_scale_ > 0.0f && action_scale_ <= 1.0f))
      throw WeightFileError("weight tensor '" + prefix + "action_scale' is " +
                            std::to_string(action_scale_) + "; must be in (0, 1]");
  }

  __builtin_cpu_init();
  avx2_ = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  x_.assign(static_cast<size_t>(padTo8(obs_dim_ + z_dim_)), 0.0f);
  for (const auto& l : layers_) h_.emplace_back(static_cast<size_t>(padTo8(l.out)), 0.0f);
  head_out_.assign(static_cast<size_t>(2 * act_dim_), 0.0f);
  mean_.setZero(act_dim_);
  log_std_.setZero(act_dim_);
  action_.setZero(act_dim_);
}

EigenTanhGaussianPolicy::Layer EigenTanhGaussianPolicy::pack(const RowMatrix& w,
                                                             const Eigen::VectorXf& b) {
  Layer l;
  l.out = static_cast<int>(w.rows());
  l.in = static_cast<int>(w.cols());
  l.in_pad = padTo8(l.in);
  l.w.assign(static_cast<size_t>(l.out) * l.in_pad, 0.0f);
  for (int r = 0; r < l.out; ++r)
    for (int c = 0; c < l.in; ++c) l.w[static_cast<size_t>(r) * l.in_pad + c] = w(r, c);
  l.b.assign(b.data(), b.data() + b.size());
  return l;
}

void EigenTanhGaussianPolicy::linear(const Layer& l, const float* x, float* y) const {
  if (avx2_) return linearAvx2(l.w.data(), l.b.data(), l.out, l.in_pad, x, y);
  using Map = Eigen::Map<const RowMatrix>;
  Eigen::Map<Eigen::VectorXf> out(y, l.out);
  out.noalias() = Map(l.w.data(), l.out, l.in_pad) * Eigen::Map<const Eigen::VectorXf>(x, l.in_pad);
  out += Eigen::Map<const Eigen::VectorXf>(l.b.data(), l.out);
}

const Eigen::VectorXf& EigenTanhGaussianPolicy::forward(bool deterministic, std::mt19937_64& rng) {
  const float* in = x_.data();
  for (size_t i = 0; i < layers_.size(); ++i) {
    float* h = h_[i].data();
    linear(layers_[i], in, h);
    for (int k = 0; k < layers_[i].out; ++k) h[k] = std::max(h[k], 0.0f);
    in = h;
  }
  linear(head_, in, head_out_.data());
  for (int k = 0; k < act_dim_; ++k) {
    mean_[k] = head_out_[k];
    log_std_[k] = std::clamp(head_out_[act_dim_ + k], kLogStdMin, kLogStdMax);
  }
  if (deterministic) {
    for (int k = 0; k < act_dim_; ++k) action_[k] = std::tanh(mean_[k]);
  } else {
    std::normal_distribution<float> normal(0.0f, 1.0f);
    for (int k = 0; k < act_dim_; ++k)
      action_[k] = std::tanh(mean_[k] + std::exp(log_std_[k]) * normal(rng));
  }
  return action_;
}

const Eigen::VectorXf& EigenTanhGaussianPolicy::act(const float* obs, const float* z,
                                                    bool deterministic, std::mt19937_64& rng) {
  for (int i = 0; i < obs_dim_; ++i) x_[i] = (obs[i] - obs_mean_[i]) * obs_inv_std_[i];
  for (int i = 0; i < z_dim_; ++i) x_[obs_dim_ + i] = z[i];
  return forward(deterministic, rng);
}

const Eigen::VectorXf& EigenTanhGaussianPolicy::act(const double* obs, const double* z,
                                                    bool deterministic, std::mt19937_64& rng) {
  for (int i = 0; i < obs_dim_; ++i)
    x_[i] = (static_cast<float>(obs[i]) - obs_mean_[i]) * obs_inv_std_[i];
  for (int i = 0; i < z_dim_; ++i) x_[obs_dim_ + i] = static_cast<float>(z[i]);
  return forward(deterministic, rng);
}

const Eigen::VectorXf& EigenTanhGaussianPolicy::act(const Eigen::VectorXf& obs,
                                                    const Eigen::VectorXf& z, bool deterministic,
                                                    std::mt19937_64& rng) {
  if (obs.size() != obs_dim_ || z.size() != z_dim_)
    throw std::invalid_argument("EigenTanhGaussianPolicy::act: got obs " +
                                std::to_string(obs.size()) + " and z " + std::to_string(z.size()) +
                                ", expected " + std::to_string(obs_dim_) + " and " +
                                std::to_string(z_dim_));
  return act(obs.data(), z.data(), deterministic, rng);
}

void setActionScale(WeightFile& w, double scale, const std::string& prefix) {
  if (scale == 1.0) return;
  w.set(prefix + "action_scale", {1}, std::vector<float>{static_cast<float>(scale)});
}

}  // namespace mlps_skills
