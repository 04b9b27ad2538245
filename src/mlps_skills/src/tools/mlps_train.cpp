// mlps_train --config config/skills/<name>.yaml --out <dir> [--profile fast] [--resume]
//            [--iterations N] [--seed S] [--beta B] [--set KEY=VALUE ...] [--quiet]
// --beta 0 trains the paper's OPML baseline (no smoothness loss) from the same file; --set
// overrides any key of the effective mlps section (after the profile), e.g.
// --set train_tasks=100 --set meta_test.tasks=20. All of them are recorded in the artifact.
// Trains an MLPS (or plain SAC, for z dim 0) skill; writes <dir>/metrics.csv,
// <dir>/checkpoint, <dir>/z_collected.csv and the artifact <dir>/skill.
#include <torch/torch.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "mlps_skills/threads.h"
#include "mlps_skills/train_run.h"

namespace {
void usage() {
  std::fprintf(stderr,
               "usage: mlps_train --config FILE --out DIR [--profile NAME] [--resume]\n"
               "                  [--iterations N] [--seed S] [--beta B] [--set KEY=VALUE ...]\n"
               "                  [--quiet]\n"
               "  --beta 0: the OPML baseline (same config without the smoothness loss)\n"
               "  --set KEY=VALUE: override a key of the mlps section after the profile\n"
               "                   (nested: meta_test.tasks=20); repeatable\n");
}
}  // namespace

int main(int argc, char** argv) {
  mlps_skills::configureComputeProcess();
  std::string config, profile;
  mlps_skills::TrainRunOptions opt;
  // --set KEY=VALUE entries, then the --iterations / --seed / --beta shortcuts (so those win):
  // all go through the same validated override of the mlps section.
  std::vector<std::string> overrides, shortcuts;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        usage();
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--config")
      config = next();
    else if (a == "--out")
      opt.out_dir = next();
    else if (a == "--profile")
      profile = next();
    else if (a == "--resume")
      opt.resume = true;
    else if (a == "--iterations")
      shortcuts.push_back("iterations=" + next());
    else if (a == "--seed")
      shortcuts.push_back("seed=" + next());
    else if (a == "--beta")
      shortcuts.push_back("beta=" + next());
    else if (a == "--set")
      overrides.push_back(next());
    else if (a == "--quiet")
      opt.progress = false;
    else {
      std::fprintf(stderr, "unknown argument '%s'\n", a.c_str());
      usage();
      return 2;
    }
  }
  if (config.empty() || opt.out_dir.empty()) {
    usage();
    return 2;
  }
  try {
    mlps_skills::SkillTrainConfig cfg = mlps_skills::readSkillTrainConfig(config, profile);
    overrides.insert(overrides.end(), shortcuts.begin(), shortcuts.end());
    mlps_skills::applyMlpsOverrides(cfg, overrides);  // recorded in the artifact's hyperparameters
    mlps_skills::TrainRunResult r = mlps_skills::runTraining(cfg, opt);
    std::printf("iterations %d, meta-test success %.3f, return %.2f\n", r.iterations,
                r.meta_test_success, r.meta_test_return);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mlps_train: %s\n", e.what());
    return 1;
  }
  return 0;
}
