// hps_train --config config/hps/<course>/<experiment>.yaml --out <dir>
//           [--resume | --resume-with-changes | --overwrite] [--steps N] [--seed S]
//           [--set KEY=VALUE ...]
// Trains HPS or a baseline (agent.algorithm) on the experiment's TPAMDP; writes progress.csv,
// eval.csv, checkpoint/ and artifact/ under --out. --resume continues from the checkpoint, and
// refuses (naming each key) if the experiment or seed differs from the checkpoint's in more than
// train.steps, train.checkpoint_every and train.progress; --resume-with-changes continues with
// the new settings anyway, printing the differences and appending them to <out>/resume_changes.txt.
// Both refuse an --out without a checkpoint. Without them, an --out that holds a run is refused
// unless --overwrite (which deletes that run first). A resumed finished run only rewrites its
// artifact.
// --seed overrides the experiment's `seed` (the learner's: initialisation, exploration, episode
// resets; the task stays the file's) and is recorded in <out>/config.yaml.
// --set KEY=VALUE (repeatable) overrides a key of the experiment after its base chain: a dotted
// path (agent.gamma=0.9, train.steps=2000; a list entry by its name: skills.box.duration=500),
// a YAML value (`~` removes the key). The experiment so resolved is what <out>/config.yaml and the
// checkpoint record, so --resume compares it like a key written in the file.
#include <torch/torch.h>

#include <iostream>
#include <string>
#include <vector>

#include "mlps_hps/trainer.h"
#include "mlps_sim/common/command_line.h"
#include "mlps_sim/common/threads.h"

int main(int argc, char** argv) {
  std::string config, out;
  bool resume = false, resume_with_changes = false, overwrite = false;
  int steps = -1;       // -1: the experiment's train.steps
  long long seed = -1;  // -1: the experiment's seed
  mlps_sim::CommandLine cli(
      "hps_train",
      "usage: hps_train --config <experiment.yaml> --out <dir> [--resume | "
      "--resume-with-changes | --overwrite] [--steps N >= 1] [--seed S >= 0] "
      "[--set KEY=VALUE ...]\n"
      "  --resume: continue the run in <dir> from its checkpoint (refused if it has none)\n"
      "  --resume-with-changes: the same, allowing settings that differ from the checkpoint's\n"
      "  --overwrite: <dir> holds a run: delete it and start over (without it: refused)");
  cli.text("--config", &config, /*required=*/true);
  cli.text("--out", &out, /*required=*/true);
  cli.flag("--resume", &resume);
  cli.flag("--resume-with-changes", &resume_with_changes);
  cli.flag("--overwrite", &overwrite);
  cli.number("--steps", &steps, 1);
  cli.number("--seed", &seed, 0LL);
  std::vector<std::string> overrides;
  cli.texts("--set", &overrides);
  if (auto status = cli.parseOrExitStatus(argc, argv)) return *status;
  mlps_sim::configureComputeProcess();  // one compute thread per process (docs/architecture.md)
  try {
    mlps_hps::Experiment e = mlps_hps::loadExperiment(config, overrides);
    if (steps > 0) e.train.steps = steps;
    if (seed >= 0) {
      e.seed = static_cast<std::uint64_t>(seed);
      e.raw["seed"] = seed;
    }
    mlps_hps::Trainer trainer(e, out, resume || resume_with_changes, resume_with_changes,
                              overwrite);
    if (!trainer.changedSettings().empty())
      std::cerr << "hps_train: resumed with changed settings (recorded in " << out
                << "/resume_changes.txt): " << trainer.changedSettings() << "\n";
    mlps_hps::EvalResult r = trainer.run();
    std::cout << "algorithm " << e.algorithm << "  high-level steps " << trainer.steps()
              << "  eval success_rate " << r.success_rate << "  mean_return " << r.mean_return
              << "  mean_barriers " << r.mean_barriers << "\n"
              << "artifact: " << out << "/artifact\n";
  } catch (const std::exception& ex) {
    std::cerr << "hps_train: " << ex.what() << "\n";
    return 1;
  }
  return 0;
}
