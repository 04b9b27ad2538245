#include "mlps_skills/policy_eigen.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace mlps_skills {
namespace {

using LinearParams = std::pair<EigenTanhGaussianPolicy::RowMatrix, Eigen::VectorXf>;

LinearParams linear(const WeightFile& w, const std::string& name, int64_t in) {
  const auto& wt = w.get(name + ".weight");
  if (wt.shape.size() != 2 || (in >= 0 && wt.shape[1] != in))
    throw WeightFileError("weight tensor '" + name + ".weight' has shape " +
                          shapeString(wt.shape) + ", expected [out, " +
                          (in >= 0 ? std::to_string(in) : std::string("in")) + "]");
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
    throw WeightFileError("weight tensor '" + trunk + "0.weight' is missing (no hidden layers "
                          "under '" + trunk + "')");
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
    auto l = linear(weights, kv.second, in);
    if (in < 0) {
      if (l.first.cols() < obs_dim_)
        throw WeightFileError("weight tensor '" + kv.second + ".weight' has " +
                              std::to_string(l.first.cols()) + " inputs, fewer than obs_mean's " +
                              std::to_string(obs_dim_));
      z_dim_ = static_cast<int>(l.first.cols()) - obs_dim_;
    }
    in = l.first.rows();
    layers_.push_back({std::move(l.first), std::move(l.second)});
  }
  auto mean = linear(weights, prefix + "mean", in);
  act_dim_ = static_cast<int>(mean.first.rows());
  auto log_std = linear(weights, prefix + "log_std", in);
  if (log_std.first.rows() != act_dim_)
    throw WeightFileError("weight tensor '" + prefix + "log_std.weight' has " +
                          std::to_string(log_std.first.rows()) + " outputs, '" + prefix +
                          "mean.weight' has " + std::to_string(act_dim_));
  head_.w.resize(2 * act_dim_, in);
  head_.w << mean.first, log_std.first;
  head_.b.resize(2 * act_dim_);
  head_.b << mean.second, log_std.second;

  x_.setZero(obs_dim_ + z_dim_);
  for (const auto& l : layers_) h_.emplace_back(Eigen::VectorXf::Zero(l.w.rows()));
  head_out_.setZero(2 * act_dim_);
  mean_.setZero(act_dim_);
  log_std_.setZero(act_dim_);
  action_.setZero(act_dim_);
}

const Eigen::VectorXf& EigenTanhGaussianPolicy::forward(bool deterministic, std::mt19937_64& rng) {
  const Eigen::VectorXf* in = &x_;
  for (size_t i = 0; i < layers_.size(); ++i) {
    h_[i].noalias() = layers_[i].w * *in;
    h_[i] = (h_[i] + layers_[i].b).cwiseMax(0.0f);
    in = &h_[i];
  }
  head_out_.noalias() = head_.w * *in;
  head_out_ += head_.b;
  mean_ = head_out_.head(act_dim_);
  log_std_ = head_out_.tail(act_dim_).cwiseMax(kLogStdMin).cwiseMin(kLogStdMax);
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

}  // namespace mlps_skills
