// hps_eval --config config/hps/<experiment>.yaml --artifact <dir> [--episodes N] [--seed S]
//          [--explore] [--max-decisions D]
// Runs a trained policy (deterministic unless --explore) N episodes on the experiment's task and
// prints the success rate and mean return. Refuses an artifact that does not match the skills.
// --max-decisions evaluates at another high-level horizon than the experiment's
// tpamdp.max_decisions (0 = only the env's horizon), e.g. how many calls a policy needs.
#include <torch/torch.h>

#include <iostream>
#include <string>
#include <utility>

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
  mlps_skills::CommandLine cli(
      "hps_eval",
      "usage: hps_eval --config <experiment.yaml> --artifact <dir> [--episodes N >= 1] "
      "[--seed S] [--explore] [--max-decisions D >= 0]");
  cli.text("--config", &config, /*required=*/true);
  cli.text("--artifact", &artifact, /*required=*/true);
  cli.number("--episodes", &episodes, 1);
  cli.number("--seed", &seed);
  cli.flag("--explore", &explore);
  cli.number("--max-decisions", &max_decisions, 0);
  if (auto status = cli.parseOrExitStatus(argc, argv)) return *status;
  mlps_skills::configureComputeProcess();  // one compute thread per process (DESIGN.md)
  try {
    mlps_hps::Experiment experiment = mlps_hps::loadExperiment(config);
    if (max_decisions >= 0) experiment.tpamdp.max_decisions = max_decisions;
    mlps_hps::ExperimentRun run = mlps_hps::openExperiment(std::move(experiment));
    auto agent = mlps_hps::loadArtifact(artifact, run);
    mlps_hps::EvalResult r =
        mlps_hps::evaluate(*run.tpamdp, *agent, run.task, episodes, seed, explore);
    std::cout << "episodes " << episodes << "\n";
    mlps_hps::writeEvalResult(std::cout, r);
  } catch (const std::exception& ex) {
    std::cerr << "hps_eval: " << ex.what() << "\n";
    return 1;
  }
  return 0;
}
