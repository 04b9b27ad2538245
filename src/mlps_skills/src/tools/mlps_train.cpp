// mlps_train --config config/skills/<name>.yaml --out <dir> [--profile fast]
//            [--resume | --overwrite] [--iterations N] [--seed S] [--beta B]
//            [--threads 1|2] [--set KEY=VALUE ...] [--quiet]
// --beta 0 trains the paper's OPML baseline (no smoothness loss) from the same file; --set
// overrides any key of the effective mlps section (after the profile), e.g.
// --set train_tasks=100 --set meta_test.tasks=20. All of them are recorded in the artifact.
// --threads 2 computes each gradient step on two threads (the mlps key `threads`; same config and
// update-to-data ratio, docs/mlps_training.md "Training on two cores").
// Trains an MLPS (or plain SAC, for z dim 0) skill; writes <dir>/metrics.csv,
// <dir>/checkpoint, <dir>/z_collected.csv, the artifact <dir>/skill (the final policy) and
// <dir>/skill_best (the policy of the best periodic meta-test; docs/mlps_training.md).
// --resume continues the run in <dir> (refused if <dir> has no checkpoint); without it a <dir>
// that holds a run is refused unless --overwrite (which deletes that run first).
// --restart-point R also writes the checkpoint without its replay, the metrics and skill_best to
// R at every checkpoint (small enough to commit); --resume-from R starts a new <dir> from it on
// another machine (the replay refilled by the restored policy).
#include <torch/torch.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "mlps_sim/common/command_line.h"
#include "mlps_sim/common/threads.h"
#include "mlps_skills/learning/train_run.h"

int main(int argc, char** argv) {
  mlps_sim::configureComputeProcess();
  std::string config, profile;
  mlps_skills::TrainRunOptions opt;
  std::vector<std::string> overrides;
  std::string iterations, seed, beta, threads;
  mlps_sim::CommandLine cli(
      "mlps_train",
      "usage: mlps_train --config FILE --out DIR [--profile NAME] [--resume | --overwrite]\n"
      "                  [--restart-point R] [--resume-from R]\n"
      "                  [--iterations N] [--seed S] [--beta B] [--threads 1|2]\n"
      "                  [--set KEY=VALUE ...] [--quiet]\n"
      "  --resume: continue the run in DIR from its checkpoint (refused if it has none)\n"
      "  --overwrite: DIR holds a run: delete it and start over (without it: refused)\n"
      "  --restart-point R: at every checkpoint also write R, the checkpoint without the\n"
      "                     replay plus metrics.csv and skill_best (small enough to commit)\n"
      "  --resume-from R: start DIR from the restart point R (replay refilled by the\n"
      "                   restored policy; not bit-identical to the original run)\n"
      "  --beta 0: the OPML baseline (same config without the smoothness loss)\n"
      "  --threads 2: each gradient step on two threads (default 1)\n"
      "  --set KEY=VALUE: override a key of the mlps section after the profile\n"
      "                   (nested: meta_test.tasks=20); repeatable");
  cli.text("--config", &config, /*required=*/true);
  cli.text("--out", &opt.out_dir, /*required=*/true);
  cli.text("--profile", &profile);
  cli.flag("--resume", &opt.resume);
  cli.flag("--overwrite", &opt.overwrite);
  cli.text("--restart-point", &opt.restart_point);
  cli.text("--resume-from", &opt.resume_from);
  // Shortcuts for --set: they go through the same validated override of the mlps section.
  cli.text("--iterations", &iterations);
  cli.text("--seed", &seed);
  cli.text("--beta", &beta);
  cli.text("--threads", &threads);
  cli.texts("--set", &overrides);
  bool quiet = false;
  cli.flag("--quiet", &quiet);
  if (auto status = cli.parseOrExitStatus(argc, argv)) return *status;
  opt.progress = !quiet;
  // The shortcuts after the --set entries, so that they win.
  if (!iterations.empty()) overrides.push_back("iterations=" + iterations);
  if (!seed.empty()) overrides.push_back("seed=" + seed);
  if (!beta.empty()) overrides.push_back("beta=" + beta);
  if (!threads.empty()) overrides.push_back("threads=" + threads);
  try {
    mlps_skills::SkillTrainConfig cfg = mlps_skills::readSkillTrainConfig(config, profile);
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
