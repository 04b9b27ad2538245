#include "mlps_hps/policy_run.h"

#include "mlps_hps/artifact.h"
#include "mlps_sim/common/command_line.h"

namespace mlps_hps {

PolicyRun openPolicyRun(const std::string& config, const std::string& artifact,
                        const RunOverrides& overrides) {
  Experiment experiment = loadExperiment(config, overrides.set);
  if (overrides.max_decisions >= 0) experiment.tpamdp.max_decisions = overrides.max_decisions;
  // Edited first, so an invalid override fails before the (slower) skill artifacts load.
  Experiment edited = withSkillDurations(experiment, overrides.skill_durations);
  PolicyRun out;
  out.run = openExperiment(std::move(experiment));
  out.agent = loadArtifact(artifact, out.run);
  if (!overrides.skill_durations.empty()) out.run = openExperiment(std::move(edited));
  return out;
}

std::pair<std::string, int> parseSkillDuration(const std::string& arg) {
  const auto eq = arg.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw mlps_sim::UsageError("--skill-duration '" + arg +
                               "' is invalid; allowed: NAME=T (a skill name, T >= 1 steps)");
  }
  const std::string name = arg.substr(0, eq);
  return {name,
          mlps_sim::parseNumber<int>("--skill-duration " + name, arg.substr(eq + 1), 1, 1000000)};
}

}  // namespace mlps_hps
