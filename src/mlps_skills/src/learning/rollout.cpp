#include "mlps_skills/learning/rollout.h"

#include <algorithm>

namespace mlps_skills {

Eigen::MatrixXd Episode::states(const std::vector<int>& dims) const {
  Eigen::MatrixXd m(steps + 1, static_cast<int>(dims.size()));
  for (int t = 0; t <= steps; ++t) {
    const float* row = t == 0 ? obs.data() : next_obs.data() + static_cast<size_t>(t - 1) * obs_dim;
    for (size_t j = 0; j < dims.size(); ++j) m(t, static_cast<int>(j)) = row[dims[j]];
  }
  return m;
}

Episode rollout(mlps_sim::Env& env, const mlps_sim::TaskParams& params, std::uint64_t seed,
                EigenTanhGaussianPolicy& policy, const std::vector<float>& z, bool deterministic,
                std::mt19937_64& rng, int max_steps, const std::vector<int>& obs_select) {
  Episode e;
  const std::vector<double>& o0 = env.reset(params, seed);
  e.obs_dim =
      obs_select.empty() ? static_cast<int>(o0.size()) : static_cast<int>(obs_select.size());
  std::vector<float> cur, next;
  selectObservation(o0, obs_select, cur);
  e.act_dim = env.actionDim();
  const int limit = std::min(max_steps, env.horizon());
  e.obs.reserve(static_cast<size_t>(limit) * e.obs_dim);
  e.next_obs.reserve(static_cast<size_t>(limit) * e.obs_dim);
  std::vector<double> act(e.act_dim);
  Eigen::VectorXf zv = Eigen::Map<const Eigen::VectorXf>(z.data(), static_cast<int>(z.size()));
  for (int t = 0; t < limit; ++t) {
    Eigen::VectorXf ov = Eigen::Map<const Eigen::VectorXf>(cur.data(), e.obs_dim);
    const Eigen::VectorXf& a = policy.act(ov, zv, deterministic, rng);
    for (int i = 0; i < e.act_dim; ++i) act[i] = policy.actionScale() * a[i];
    mlps_sim::StepResult r = env.step(act);
    selectObservation(env.observation(), obs_select, next);
    recordTransition(e, cur, a.data(), r, next);
    cur.swap(next);
    if (r.done) break;
  }
  if (e.reason.empty()) e.reason = "cut";
  return e;
}

void recordTransition(Episode& e, const std::vector<float>& obs, const float* action,
                      const mlps_sim::StepResult& r, const std::vector<float>& next_obs) {
  e.obs.insert(e.obs.end(), obs.begin(), obs.end());
  e.action.insert(e.action.end(), action, action + e.act_dim);
  e.reward.push_back(static_cast<float>(r.reward));
  e.next_obs.insert(e.next_obs.end(), next_obs.begin(), next_obs.end());
  e.terminal.push_back(r.done && !r.truncated ? 1.0f : 0.0f);
  recordStep(e, r);
}

void recordStep(Episode& e, const mlps_sim::StepResult& r) {
  e.ret += r.reward;
  ++e.steps;
  e.success = e.success || r.success;
  e.success_at_end = r.success;
  if (r.done) e.reason = r.reason;
}

void selectObservation(const std::vector<double>& o, const std::vector<int>& idx,
                       std::vector<float>& out) {
  if (idx.empty()) {
    out.assign(o.begin(), o.end());
    return;
  }
  out.resize(idx.size());
  for (size_t i = 0; i < idx.size(); ++i) out[i] = static_cast<float>(o.at(idx[i]));
}

mlps_sim::ObsLayout selectLayout(const mlps_sim::ObsLayout& full,
                                 const std::vector<std::string>& names) {
  if (names.empty()) return full;
  mlps_sim::ObsLayout out;
  for (const auto& n : names) out.add(n, full.entry(n).size);
  return out;
}

}  // namespace mlps_skills
