#include "mlps_skills/rollout.h"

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
                std::mt19937_64& rng, int max_steps) {
  Episode e;
  const std::vector<double>& o0 = env.reset(params, seed);
  e.obs_dim = static_cast<int>(o0.size());
  e.act_dim = env.actionDim();
  const int limit = std::min(max_steps, env.horizon());
  e.obs.reserve(static_cast<size_t>(limit) * e.obs_dim);
  e.next_obs.reserve(static_cast<size_t>(limit) * e.obs_dim);
  std::vector<float> cur(o0.begin(), o0.end());
  std::vector<double> act(e.act_dim);
  Eigen::VectorXf zv = Eigen::Map<const Eigen::VectorXf>(z.data(), static_cast<int>(z.size()));
  for (int t = 0; t < limit; ++t) {
    Eigen::VectorXf ov = Eigen::Map<const Eigen::VectorXf>(cur.data(), e.obs_dim);
    const Eigen::VectorXf& a = policy.act(ov, zv, deterministic, rng);
    for (int i = 0; i < e.act_dim; ++i) act[i] = a[i];
    mlps_sim::StepResult r = env.step(act);
    const std::vector<double>& o = env.observation();
    e.obs.insert(e.obs.end(), cur.begin(), cur.end());
    e.action.insert(e.action.end(), a.data(), a.data() + e.act_dim);
    e.reward.push_back(static_cast<float>(r.reward));
    cur.assign(o.begin(), o.end());
    e.next_obs.insert(e.next_obs.end(), cur.begin(), cur.end());
    e.terminal.push_back(r.done && !r.truncated ? 1.0f : 0.0f);
    e.ret += r.reward;
    ++e.steps;
    if (r.done) {
      e.success = r.success;
      e.reason = r.reason;
      break;
    }
  }
  if (e.reason.empty()) e.reason = "cut";
  return e;
}

}  // namespace mlps_skills
