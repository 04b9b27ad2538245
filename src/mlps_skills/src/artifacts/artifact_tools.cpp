#include "mlps_skills/artifacts/artifact_tools.h"

#include <stdexcept>

#include "mlps_skills/artifacts/torch_weights.h"
#include "mlps_skills/runtime/policy_eigen.h"

namespace mlps_skills {

YAML::Node artifactEnvSection(const SkillMeta& meta, const char* key) {
  const YAML::Node hp = meta.hyperparameters;
  if (hp && hp.IsMap() && hp["env"] && hp["env"][key]) return YAML::Clone(hp["env"][key]);
  return YAML::Node(YAML::NodeType::Map);
}

MlpsConfig artifactMlpsConfig(const SkillMeta& meta) {
  YAML::Node hp = meta.hyperparameters && meta.hyperparameters.IsMap()
                      ? YAML::Clone(meta.hyperparameters)
                      : YAML::Node(YAML::NodeType::Map);
  hp.remove("env");
  return readMlpsConfig(mlps_sim::ConfigReader(hp, "hyperparameters"));
}

std::unique_ptr<mlps_sim::Env> makeArtifactEnv(const SkillMeta& meta) {
  return makeArtifactEnv(meta, artifactEnvSection(meta, "robot_config"),
                         artifactEnvSection(meta, "family_config"));
}

std::unique_ptr<mlps_sim::Env> makeArtifactEnv(const SkillMeta& meta, const YAML::Node& rc,
                                               const YAML::Node& fc) {
  auto env = mlps_sim::makeEnv(meta.robot, mlps_sim::ConfigReader(rc, "robot_config"), meta.family,
                               mlps_sim::ConfigReader(fc, "family_config"));
  mlps_sim::Rng probe(0);
  env->reset(env->family().sample(probe), 0);
  if (!(env->layout() == meta.layout()))
    throw ArtifactError("skill '" + meta.name + "': the observation layout of " + meta.robot +
                        " x " + meta.family + " differs from the artifact's");
  return env;
}

ArtifactEncoder loadArtifactEncoder(const Artifact& a) {
  const SkillMeta& meta = a.meta;
  ArtifactEncoder out;
  if (meta.z_dim == 0) return out;
  const MlpsConfig m = artifactMlpsConfig(meta);
  try {
    out.spec = makeContextSpec(m, meta.policyLayout(), meta.encoder_inputs, meta.action_dim);
  } catch (const std::invalid_argument& e) {
    throw ArtifactError("skill '" + meta.name +
                        "': encoder_inputs must be among policy_inputs: " + e.what());
  }
  const EncoderSpec es = makeEncoderSpec(m, out.spec, meta.z_dim);
  out.net = makeEncoder(es);
  importModule(*out.net, "encoder.", a.weights);  // throws naming a missing / misshaped tensor
  out.net->eval();
  return out;
}

std::vector<mlps_sim::TaskParams> setTaskTasks(const mlps_sim::TaskFamily& family,
                                               std::uint64_t task_seed, int first, int n) {
  std::vector<mlps_sim::TaskParams> out;
  for (int i = first; i < first + n; ++i) {
    mlps_sim::Rng rng(task_seed + static_cast<std::uint64_t>(i));
    out.push_back(family.sample(rng));
  }
  return out;
}

BoundsResult artifactBounds(const Artifact& a, mlps_sim::Env& env,
                            const std::vector<mlps_sim::TaskParams>& tasks, std::uint64_t seed) {
  const MlpsConfig m = artifactMlpsConfig(a.meta);
  EigenTanhGaussianPolicy policy(a.weights);
  ArtifactEncoder enc = loadArtifactEncoder(a);
  return collectBounds(env, policy, enc.net.get(), enc.spec, m.meta_test, m.bounds, a.meta.z_dim,
                       tasks, seed, a.meta.policyIndices());
}

}  // namespace mlps_skills
