#include "mlps_skills/artifacts/synthetic_artifact.h"

#include <stdexcept>

namespace mlps_skills {

Artifact makeSyntheticArtifact(const SyntheticArtifactSpec& s) {
  if (s.action_dim < 1 || s.z_dim < 0 || s.hidden_layers < 1 || s.padding_hidden < 0)
    throw std::invalid_argument(
        "synthetic artifact: action_dim >= 1, z_dim >= 0, hidden_layers >= 1");
  Artifact a;
  SkillMeta& m = a.meta;
  m.name = s.name;
  m.robot = s.robot;
  m.family = s.family;
  m.kind = s.z_dim > 0 ? "parameterized" : "discrete";
  m.z_dim = s.z_dim;
  m.action_dim = s.action_dim;
  m.duration = s.duration;
  m.bounds.lower = s.z_lower.empty() ? std::vector<double>(s.z_dim, -1.0) : s.z_lower;
  m.bounds.upper = s.z_upper.empty() ? std::vector<double>(s.z_dim, 1.0) : s.z_upper;
  m.observation = SkillMeta::entriesOf(s.layout);
  for (const auto& e : m.observation) m.policy_inputs.push_back(e.name);
  if (!s.policy_inputs.empty()) m.policy_inputs = s.policy_inputs;
  if (s.z_dim > 0) m.encoder_inputs = {m.observation.front().name};
  m.provenance.git_commit = "synthetic";
  m.provenance.metrics["z_gain"] = s.z_gain;

  const int obs = m.policyInputDim(), in = obs + s.z_dim;
  const int units = 1 + 2 * s.z_dim, h = units + s.padding_hidden;
  WeightFile& w = a.weights;
  std::vector<float> w0(static_cast<size_t>(h) * in, 0.0f), b0(h, 0.0f);
  b0[0] = 1.0f;  // the constant unit
  for (int j = 0; j < s.z_dim; ++j) {
    w0[static_cast<size_t>(1 + 2 * j) * in + obs + j] = 1.0f;   // relu(z_j)
    w0[static_cast<size_t>(2 + 2 * j) * in + obs + j] = -1.0f;  // relu(-z_j)
  }
  w.set("actor.trunk.0.weight", {h, in}, w0);
  w.set("actor.trunk.0.bias", {h}, b0);
  for (int l = 1; l < s.hidden_layers; ++l) {  // identity on the units (they are >= 0)
    std::vector<float> wi(static_cast<size_t>(h) * h, 0.0f);
    for (int u = 0; u < units; ++u) wi[static_cast<size_t>(u) * h + u] = 1.0f;
    const std::string p = "actor.trunk." + std::to_string(2 * l);
    w.set(p + ".weight", {h, h}, wi);
    w.set(p + ".bias", {h}, std::vector<float>(h, 0.0f));
  }
  std::vector<float> mw(static_cast<size_t>(s.action_dim) * h, 0.0f), mb(s.action_dim, 0.0f);
  for (int i = 0; i < s.action_dim; ++i) {
    mw[static_cast<size_t>(i) * h] =
        i < static_cast<int>(s.action_bias.size()) ? static_cast<float>(s.action_bias[i]) : 0.0f;
    if (s.z_dim > 0) {
      const int j = i % s.z_dim;
      mw[static_cast<size_t>(i) * h + 1 + 2 * j] = static_cast<float>(s.z_gain);
      mw[static_cast<size_t>(i) * h + 2 + 2 * j] = static_cast<float>(-s.z_gain);
    }
  }
  w.set("actor.mean.weight", {s.action_dim, h}, mw);
  w.set("actor.mean.bias", {s.action_dim}, mb);
  w.set("actor.log_std.weight", {s.action_dim, h},
        std::vector<float>(static_cast<size_t>(s.action_dim) * h, 0.0f));
  w.set("actor.log_std.bias", {s.action_dim}, std::vector<float>(s.action_dim, -1.0f));
  w.set("actor.obs_mean", {obs}, std::vector<float>(obs, 0.0f));
  w.set("actor.obs_std", {obs}, std::vector<float>(obs, 1.0f));
  if (s.z_dim > 0) {  // a stand-in encoder: the serving path never runs it
    w.set("encoder.net.0.weight", {2 * s.z_dim, 1}, std::vector<float>(2 * s.z_dim, 0.0f));
    w.set("encoder.net.0.bias", {2 * s.z_dim}, std::vector<float>(2 * s.z_dim, 0.0f));
  }
  validateMeta(m);
  validateWeights(m, w);
  return a;
}

void writeSyntheticArtifact(const std::string& dir, const SyntheticArtifactSpec& spec) {
  const Artifact a = makeSyntheticArtifact(spec);
  saveArtifact(dir, a.meta, a.weights);
}

}  // namespace mlps_skills
