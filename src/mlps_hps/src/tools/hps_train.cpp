// hps_train --config config/hps/<experiment>.yaml --out <dir> [--resume] [--steps N]
// Trains HPS or a baseline (agent.algorithm) on the experiment's TPAMDP; writes progress.csv,
// eval.csv, checkpoint/ and artifact/ under --out. --resume continues from the checkpoint.
#include <torch/torch.h>

#include <cstdlib>
#include <iostream>
#include <string>

#include "mlps_hps/trainer.h"

int main(int argc, char** argv) {
  std::string config, out;
  bool resume = false;
  int steps = -1;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--config" && i + 1 < argc) config = argv[++i];
    else if (a == "--out" && i + 1 < argc) out = argv[++i];
    else if (a == "--resume") resume = true;
    else if (a == "--steps" && i + 1 < argc) steps = std::atoi(argv[++i]);
    else {
      std::cerr << "usage: hps_train --config <experiment.yaml> --out <dir> [--resume] [--steps N]\n";
      return 2;
    }
  }
  if (config.empty() || out.empty()) {
    std::cerr << "usage: hps_train --config <experiment.yaml> --out <dir> [--resume] [--steps N]\n";
    return 2;
  }
  torch::set_num_threads(1);
  try {
    mlps_hps::Experiment e = mlps_hps::loadExperiment(config);
    if (steps > 0) e.train.steps = steps;
    mlps_hps::Trainer trainer(e, out, resume);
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
