// hps_eval --config config/hps/<experiment>.yaml --artifact <dir> [--episodes N] [--seed S]
//          [--explore] [--max-decisions D]
// Runs a trained policy (deterministic unless --explore) N episodes on the experiment's task and
// prints the success rate and mean return. Refuses an artifact that does not match the skills.
// --max-decisions evaluates at another high-level horizon than the experiment's
// tpamdp.max_decisions (0 = only the env's horizon), e.g. how many calls a policy needs.
#include <torch/torch.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>

#include "mlps_hps/artifact.h"
#include "mlps_hps/experiment.h"
#include "mlps_hps/trainer.h"
#include "mlps_skills/threads.h"

int main(int argc, char** argv) {
  std::string config, artifact;
  int episodes = 20;
  unsigned long long seed = 12345;
  bool explore = false;
  int max_decisions = -1;  // -1: the experiment's
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--config" && i + 1 < argc)
      config = argv[++i];
    else if (a == "--artifact" && i + 1 < argc)
      artifact = argv[++i];
    else if (a == "--episodes" && i + 1 < argc)
      episodes = std::atoi(argv[++i]);
    else if (a == "--seed" && i + 1 < argc)
      seed = std::strtoull(argv[++i], nullptr, 10);
    else if (a == "--explore")
      explore = true;
    else if (a == "--max-decisions" && i + 1 < argc)
      max_decisions = std::atoi(argv[++i]);
    else {
      config.clear();
      break;
    }
  }
  if (config.empty() || artifact.empty() || episodes < 1 || max_decisions < -1) {
    std::cerr << "usage: hps_eval --config <experiment.yaml> --artifact <dir> [--episodes N] "
                 "[--seed S] [--explore] [--max-decisions D >= 0]\n";
    return 2;
  }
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
