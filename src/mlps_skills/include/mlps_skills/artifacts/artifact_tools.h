// What evaluating or retraining a skill artifact needs beyond acting (mlps_eval, dtw_cv, the
// collector and trainer nodes): the env it was trained on, its context encoder, and the
// parameter bounds of Sec. 3.2 computed exactly as mlps_train and `mlps_eval --bounds` compute
// them (collectBounds: repeated meta-tests in an in-process copy of the env).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mlps_sim/env.h"
#include "mlps_skills/artifacts/artifact.h"
#include "mlps_skills/learning/encoder.h"
#include "mlps_skills/learning/meta_test.h"
#include "mlps_skills/mlps_config.h"

namespace mlps_skills {

// The artifact's hyperparameters (its `mlps` section, without `env`), validated.
MlpsConfig artifactMlpsConfig(const SkillMeta& meta);

// The env of the artifact's robot and family with its stored robot/family configs (reset once,
// so its layout is known). Throws if its observation layout differs from the artifact's.
std::unique_ptr<mlps_sim::Env> makeArtifactEnv(const SkillMeta& meta);
// The artifact's stored `env.robot_config` / `env.family_config` section (key), a copy; an empty
// map if it has none.
YAML::Node artifactEnvSection(const SkillMeta& meta, const char* key);
// The same robot and family with other configs (e.g. a wider task range); the layout must match.
std::unique_ptr<mlps_sim::Env> makeArtifactEnv(const SkillMeta& meta,
                                               const YAML::Node& robot_config,
                                               const YAML::Node& family_config);

// The context encoder phi(z | context) of an artifact: its `encoder.*` weights in the network
// the hyperparameters describe, in eval mode, and what one context row is. `net` is null for a
// discrete skill (z_dim 0).
struct ArtifactEncoder {
  ContextSpec spec;
  std::shared_ptr<ContextEncoderImpl> net;
};
// Throws ArtifactError / WeightFileError naming what is missing.
ArtifactEncoder loadArtifactEncoder(const Artifact& a);

// Tasks as sim_node's ~set_task draws them for a collector: task i (i = first .. first + n - 1)
// is family.sample(Rng(task_seed + i)).
std::vector<mlps_sim::TaskParams> setTaskTasks(const mlps_sim::TaskFamily& family,
                                               std::uint64_t task_seed, int first, int n);

// collectBounds (meta_test.h) of the artifact's policy and encoder on `tasks`, with the
// artifact's meta_test and bounds settings, in `env` (makeArtifactEnv's).
BoundsResult artifactBounds(const Artifact& a, mlps_sim::Env& env,
                            const std::vector<mlps_sim::TaskParams>& tasks, std::uint64_t seed);

}  // namespace mlps_skills
