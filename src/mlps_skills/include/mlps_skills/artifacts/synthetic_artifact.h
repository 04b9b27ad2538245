// Small hand-built skill artifacts with a known policy, for tests, benchmarks and demos of the
// serving path (skill_server, hot reload) without a training run: the actor is exact,
//   action[i] = tanh(action_bias[i] + z_gain * z[i % z_dim])   (observation ignored),
// built from ReLU units (one constant unit, and relu(z_j), relu(-z_j) per z dim).
// Regenerate the rostest fixtures with `mlps_make_artifact` (src/mlps_skills/README.md).
#pragma once

#include <string>
#include <vector>

#include "mlps_sim/observation.h"
#include "mlps_skills/artifacts/artifact.h"

namespace mlps_skills {

struct SyntheticArtifactSpec {
  std::string name = "synthetic", robot = "point", family = "goal";
  mlps_sim::ObsLayout layout;              // the env's observation layout
  std::vector<std::string> policy_inputs;  // default: every layout entry
  int action_dim = 2;
  int z_dim = 2;
  int duration = 100;
  std::vector<double> z_lower, z_upper;  // default: [-1, 1] per dim
  std::vector<double> action_bias;       // pre-tanh, default zeros
  double z_gain = 1.0;
  int padding_hidden = 0;  // extra zero units per hidden layer (benchmarks: realistic sizes)
  int hidden_layers = 1;   // >= 1; layers after the first pass the units through
};

// Meta and weights of the spec (validated as saveArtifact would).
Artifact makeSyntheticArtifact(const SyntheticArtifactSpec& spec);
void writeSyntheticArtifact(const std::string& dir, const SyntheticArtifactSpec& spec);

}  // namespace mlps_skills
