// hps_eval --config config/hps/<experiment>.yaml --artifact <dir> [--episodes N] [--seed S]
//          [--explore] [--max-decisions D] [--skill-duration NAME=T ...]
// Runs a trained policy (deterministic unless --explore) N episodes on the experiment's task and
// prints the success rate and mean return. Refuses an artifact that does not match the skills.
// --max-decisions evaluates at another high-level horizon than the experiment's
// tpamdp.max_decisions (0 = only the env's horizon), e.g. how many calls a policy needs.
// --skill-duration box=500 runs the policy with skill `box` calls of up to 500 low-level steps
// instead of the T it was trained with (the artifact is checked against the configured skills
// first); each override is printed with the result (skill_duration_<name> T).
#include <torch/torch.h>

#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include "mlps_hps/artifact.h"
#include "mlps_hps/experiment.h"
#include "mlps_hps/trainer.h"
#include "mlps_skills/command_line.h"
#include "mlps_skills/threads.h"

int main(int argc, char** argv) {
  std::string config, artifact;
  int episodes = 20;
  unsigned long long seed = 12345;
  bool explore = false;
  int max_decisions = -1;  // -1: the experiment's
  std::vector<std::string> durations;
  mlps_skills::CommandLine cli(
      "hps_eval",
      "usage: hps_eval --config <experiment.yaml> --artifact <dir> [--episodes N >= 1] "
      "[--seed S] [--explore] [--max-decisions D >= 0] [--skill-duration NAME=T ...]");
  cli.text("--config", &config, /*required=*/true);
  cli.text("--artifact", &artifact, /*required=*/true);
  cli.number("--episodes", &episodes, 1);
  cli.number("--seed", &seed);
  cli.flag("--explore", &explore);
  cli.number("--max-decisions", &max_decisions, 0);
  cli.texts("--skill-duration", &durations);
  if (auto status = cli.parseOrExitStatus(argc, argv)) return *status;
  std::vector<std::pair<std::string, int>> skill_durations;
  for (const std::string& d : durations) {
    const auto eq = d.find('=');
    if (eq == std::string::npos || eq == 0) {
      std::cerr << "hps_eval: --skill-duration '" << d << "' is invalid; allowed: NAME=T\n";
      return 2;
    }
    try {
      skill_durations.emplace_back(
          d.substr(0, eq), mlps_skills::parseNumber<int>("--skill-duration " + d.substr(0, eq),
                                                         d.substr(eq + 1), 1, 1000000));
    } catch (const mlps_skills::UsageError& ex) {
      std::cerr << "hps_eval: " << ex.what() << "\n";
      return 2;
    }
  }
  mlps_skills::configureComputeProcess();  // one compute thread per process (DESIGN.md)
  try {
    mlps_hps::Experiment experiment = mlps_hps::loadExperiment(config);
    if (max_decisions >= 0) experiment.tpamdp.max_decisions = max_decisions;
    mlps_hps::Experiment edited = mlps_hps::withSkillDurations(experiment, skill_durations);
    mlps_hps::ExperimentRun trained_with = mlps_hps::openExperiment(std::move(experiment));
    auto agent = mlps_hps::loadArtifact(artifact, trained_with);
    mlps_hps::ExperimentRun run = skill_durations.empty()
                                      ? std::move(trained_with)
                                      : mlps_hps::openExperiment(std::move(edited));
    mlps_hps::EvalResult r =
        mlps_hps::evaluate(*run.tpamdp, *agent, run.task, episodes, seed, explore);
    std::cout << "episodes " << episodes << "\n";
    for (const auto& [name, steps] : skill_durations)
      std::cout << "skill_duration_" << name << " " << steps << "\n";
    mlps_hps::writeEvalResult(std::cout, r);
  } catch (const std::exception& ex) {
    std::cerr << "hps_eval: " << ex.what() << "\n";
    return 1;
  }
  return 0;
}
