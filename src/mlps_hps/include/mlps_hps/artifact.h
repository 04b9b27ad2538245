// HPS artifact: a directory with hps.yaml (algorithm, high-level state layout, the skill list the
// policy was trained over, the agent config, the weights digest) and weights.pt. Loading refuses
// an artifact whose skills (count, order, names, kinds, z dims, bounds, durations), state layout
// or dims differ from the configured ones, naming the first mismatch.
//
// hps.yaml (read as strictly as skill.yaml: an unknown format is refused naming the allowed one,
// an unknown field naming it, a missing one naming it):
//   format: mlps_hps/2           (mlps_hps/1 had no weights digest: scripts/stamp_digest.py)
//   algorithm: <agentRegistry name>
//   state: [names]  state_dim: int >= 1
//   skills: [{name, kind: parameterized | discrete, z_dim, z_lower, z_upper, duration}, ...]
//   agent: {...}                  the agent config it was trained with
//   weights: {file: weights.pt, sha256: <64 hex digits>}   SHA-256 of weights.pt, checked on load
//   provenance: {blas_core}       optional
#pragma once

#include <yaml-cpp/yaml.h>

#include <memory>
#include <string>
#include <vector>

#include "mlps_hps/agent.h"

namespace mlps_hps {

class ArtifactError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ArtifactMeta {
  std::string algorithm;
  std::vector<std::string> state;  // high-level state layout entries
  int state_dim = 0;
  std::vector<mlps_skills::SkillInfo> skills;
  YAML::Node agent;  // the agent config it was trained with
  // Provenance (hps.yaml provenance.blas_core): the OpenBLAS kernels of the process that saved
  // it, which saveArtifact fills in; "" for artifacts saved before it was recorded.
  std::string blas_core;
  // hps.yaml's weights.sha256 as read (readArtifactMeta); saveArtifact ignores it and records the
  // digest of the weights it writes.
  std::string weights_sha256;
};

// The one format this build reads and writes.
inline constexpr const char* kArtifactFormat = "mlps_hps/2";

void saveArtifact(const std::string& dir, const ArtifactMeta& meta, PamdpAgent& agent);
// Parses and checks hps.yaml (every field; see above). Throws ArtifactError naming the file and
// the field.
ArtifactMeta readArtifactMeta(const std::string& dir);
// Throws ArtifactError naming the mismatch between the artifact and the configuration.
void checkArtifact(const ArtifactMeta& meta, const std::vector<std::string>& state, int state_dim,
                   const std::vector<mlps_skills::SkillInfo>& skills);
// Checks, builds the agent from the artifact's own agent config and loads its weights, after
// checking weights.pt's SHA-256 against hps.yaml's (libtorch's zip reader does not check its CRCs:
// a flipped bit would load). The error names the file, the expected and the actual digest.
std::unique_ptr<PamdpAgent> loadArtifact(const std::string& dir,
                                         const std::vector<std::string>& state,
                                         const AgentContext& ctx);
struct ExperimentRun;
// The same for the state layout and skills of an opened experiment (mlps_hps/experiment.h).
std::unique_ptr<PamdpAgent> loadArtifact(const std::string& dir, const ExperimentRun& run);

}  // namespace mlps_hps
