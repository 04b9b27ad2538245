// Skill artifact: a directory holding `skill.yaml` (what the skill is, how to feed it, where it
// came from) and `weights.bin` (a WeightFile with actor.*, encoder.* and whatever else the trainer
// adds). Written by mlps_train, read by mlps_eval, the skill servers and the HPS trainer.
//
// skill.yaml:
//   format_version: 2   (1 had no weights.sha256; scripts/stamp_digest.py turns a 1 into a 2)
//   name, robot, family: strings;  kind: parameterized | discrete
//   z_dim: int (0 for discrete);  action_dim: int;  duration: default T (low-level steps)
//   bounds: {lower: [z_dim numbers], upper: [z_dim numbers]}
//   observation: [{name: x, size: 1}, ...]   the env's observation layout, in order
//   policy_inputs: [names]    layout entries the actor sees, concatenated in this order
//   encoder_inputs: [names]   layout entries the context encoder (and DTW) sees
//   hyperparameters: {...}    copied from the training config
//   provenance: {git_commit, seed, steps, metrics: {name: number}}
//   weights: {file: weights.bin, sha256: <64 hex digits>, tensors: {name: [shape], ...}}
//     the SHA-256 of the weights file's bytes (artifacts/digest.h) and every tensor's shape
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "mlps_sim/observation.h"
#include "mlps_skills/artifacts/weights.h"
#include "mlps_skills/learning/bounds.h"

namespace mlps_skills {

class ArtifactError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ObsEntry {
  std::string name;
  int size = 0;
};

struct Provenance {
  std::string git_commit;
  uint64_t seed = 0;
  uint64_t steps = 0;
  std::map<std::string, double> metrics;  // final meta-test numbers (success_rate, return, ...)
  // The OpenBLAS kernels of the process that trained it (blasCoreName()): floats, and so a
  // seed's run, differ between kernel sets. "" in artifacts that did not record it.
  std::string blas_core;
};

struct SkillMeta {
  static constexpr int kFormatVersion = 2;
  std::string name, robot, family;
  std::string kind = "parameterized";  // parameterized | discrete
  int z_dim = 0;
  int action_dim = 0;  // not in the original contract: needed to check the actor's output shape
  int duration = 0;
  ParamBounds bounds;
  std::vector<ObsEntry> observation;
  std::vector<std::string> policy_inputs, encoder_inputs;
  YAML::Node hyperparameters;
  Provenance provenance;

  mlps_sim::ObsLayout layout() const;
  // What the actor reads: the policy_inputs entries in order. The context encoder's rows index
  // into this (the trainer stores only the policy's inputs).
  mlps_sim::ObsLayout policyLayout() const;
  // Observation indices of the actor's / encoder's inputs (layout order of the names given).
  std::vector<int> policyIndices() const;
  std::vector<int> encoderIndices() const;
  int policyInputDim() const { return static_cast<int>(policyIndices().size()); }
  // From an env's layout: every entry, in order.
  static std::vector<ObsEntry> entriesOf(const mlps_sim::ObsLayout& layout);
};

// Field checks: non-empty names, kind, z_dim vs kind and bounds, finite lower <= upper, sizes,
// input names present in the layout, duration and action_dim >= 1. Throws ArtifactError.
void validateMeta(const SkillMeta& meta);
// Weights against the meta: the actor (EigenTanhGaussianPolicy's tensors) takes policyInputDim()
// observations plus z_dim and emits action_dim; a parameterized skill has encoder.* tensors.
void validateWeights(const SkillMeta& meta, const WeightFile& weights);

YAML::Node toYaml(const SkillMeta& meta, const WeightFile& weights);
// `where` prefixes errors (the file path). Does not look at weights (see loadArtifact).
SkillMeta metaFromYaml(const YAML::Node& node, const std::string& where);

struct Artifact {
  SkillMeta meta;
  WeightFile weights;
};

// Validates, writes into `<dir>.tmp-XXXXXX` beside it, fsyncs, then renames into place
// (replacing an existing artifact). On any failure nothing exists under `dir` that was not there
// before, and the temporary directory is removed. Throws ArtifactError.
void saveArtifact(const std::string& dir, const SkillMeta& meta, const WeightFile& weights);
// Checks every field, the weight file's SHA-256 against skill.yaml's weights.sha256 (the error
// names the file, the expected and the actual digest), the file itself (truncation, checksum),
// that its tensors are exactly the ones skill.yaml lists with those shapes, and validateWeights.
// Throws ArtifactError naming the directory and what is wrong.
Artifact loadArtifact(const std::string& dir);

namespace detail {
// Test hook: called with the temporary directory after both files are written, just before the
// rename. A throwing hook simulates a crash/failure at the worst moment.
std::function<void(const std::string&)>& artifactSaveHook();
}  // namespace detail

}  // namespace mlps_skills
