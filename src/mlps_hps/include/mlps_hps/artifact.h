// HPS artifact: a directory with hps.yaml (algorithm, high-level state layout, the skill list the
// policy was trained over, the agent config) and weights.pt. Loading refuses an artifact whose
// skills (count, order, names, kinds, z dims, bounds, durations), state layout or dims differ
// from the configured ones, naming the first mismatch.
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
};

void saveArtifact(const std::string& dir, const ArtifactMeta& meta, PamdpAgent& agent);
ArtifactMeta readArtifactMeta(const std::string& dir);
// Throws ArtifactError naming the mismatch between the artifact and the configuration.
void checkArtifact(const ArtifactMeta& meta, const std::vector<std::string>& state, int state_dim,
                   const std::vector<mlps_skills::SkillInfo>& skills);
// Checks, builds the agent from the artifact's own agent config and loads its weights.
std::unique_ptr<PamdpAgent> loadArtifact(const std::string& dir,
                                         const std::vector<std::string>& state,
                                         const AgentContext& ctx);
struct ExperimentRun;
// The same for the state layout and skills of an opened experiment (mlps_hps/experiment.h).
std::unique_ptr<PamdpAgent> loadArtifact(const std::string& dir, const ExperimentRun& run);

}  // namespace mlps_hps
