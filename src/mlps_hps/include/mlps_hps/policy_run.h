// A trained HPS policy opened on its experiment, as the evaluation tools run it (hps_eval,
// hps_trace): the artifact is checked against the experiment as configured, then the run may
// differ from it in the high-level horizon and in skill durations, so one can ask how the same
// policy does with more calls or with longer skill calls.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "mlps_hps/agent.h"
#include "mlps_hps/experiment.h"

namespace mlps_hps {

struct RunOverrides {
  int max_decisions = -1;  // >= 0: tpamdp.max_decisions (0 = only the env's horizon); -1: as is
  std::vector<std::pair<std::string, int>> skill_durations;  // (skill name, low-level steps)
  // --set KEY=VALUE entries: part of the experiment as configured (the artifact is checked
  // against them), e.g. the skill artifacts a run of scripts/run_hps_comparisons.sh swapped.
  std::vector<std::string> set;
};

struct PolicyRun {
  ExperimentRun run;  // the experiment with the overrides applied
  std::unique_ptr<PamdpAgent> agent;
};

// Throws ArtifactError when the artifact does not match the experiment file's skills and state
// (before any override: a policy trained with other durations is refused, not re-labelled), and
// ConfigError for an override naming no configured skill or an invalid duration.
PolicyRun openPolicyRun(const std::string& config, const std::string& artifact,
                        const RunOverrides& overrides);

// One --skill-duration argument, "NAME=T" with T in [1, 1000000] low-level steps. Throws
// mlps_sim::UsageError naming the argument and what is allowed.
std::pair<std::string, int> parseSkillDuration(const std::string& arg);

}  // namespace mlps_hps
