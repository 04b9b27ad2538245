// hps_eval --config config/hps/<course>/<experiment>.yaml --artifact <dir> [--episodes N] [--seed
// S]
//          [--explore] [--max-decisions D] [--skill-duration NAME=T ...] [--set KEY=VALUE ...]
// Runs a trained policy (deterministic unless --explore) N episodes on the experiment's task and
// prints the success rate and mean return. Refuses an artifact that does not match the skills.
// --max-decisions evaluates at another high-level horizon than the experiment's
// tpamdp.max_decisions (0 = only the env's horizon), e.g. how many calls a policy needs.
// --skill-duration box=500 runs the policy with skill `box` calls of up to 500 low-level steps
// instead of the T it was trained with (the artifact is checked against the configured skills
// first); each override is printed with the result (skill_duration_<name> T). --set KEY=VALUE
// as in hps_train: the experiment the policy was trained with, if it was trained with --set.
#include <torch/torch.h>

#include <iostream>
#include <string>
#include <vector>

#include "mlps_hps/policy_run.h"
#include "mlps_hps/trainer.h"
#include "mlps_sim/common/command_line.h"
#include "mlps_sim/common/threads.h"

int main(int argc, char** argv) {
  std::string config, artifact;
  int episodes = 20;
  unsigned long long seed = 12345;
  bool explore = false;
  mlps_hps::RunOverrides overrides;
  mlps_sim::CommandLine cli(
      "hps_eval",
      "usage: hps_eval --config <experiment.yaml> --artifact <dir> [--episodes N >= 1] "
      "[--seed S] [--explore] [--max-decisions D >= 0] [--skill-duration NAME=T ...] [--set "
      "KEY=VALUE ...]");
  cli.text("--config", &config, /*required=*/true);
  cli.text("--artifact", &artifact, /*required=*/true);
  cli.number("--episodes", &episodes, 1);
  cli.number("--seed", &seed);
  cli.flag("--explore", &explore);
  cli.number("--max-decisions", &overrides.max_decisions, 0);
  cli.each("--skill-duration", [&overrides](const std::string& v) {
    overrides.skill_durations.push_back(mlps_hps::parseSkillDuration(v));
  });
  cli.texts("--set", &overrides.set);
  if (auto status = cli.parseOrExitStatus(argc, argv)) return *status;
  mlps_sim::configureComputeProcess();  // one compute thread per process (docs/architecture.md)
  try {
    mlps_hps::PolicyRun p = mlps_hps::openPolicyRun(config, artifact, overrides);
    mlps_hps::EvalResult r =
        mlps_hps::evaluate(*p.run.tpamdp, *p.agent, p.run.task, episodes, seed, explore);
    std::cout << "episodes " << episodes << "\n";
    for (const auto& [name, steps] : overrides.skill_durations)
      std::cout << "skill_duration_" << name << " " << steps << "\n";
    mlps_hps::writeEvalResult(std::cout, r);
  } catch (const std::exception& ex) {
    std::cerr << "hps_eval: " << ex.what() << "\n";
    return 1;
  }
  return 0;
}
