// The CI-sized check of our P-DQN against its paper's domain: on Platform, with the shipped
// config/hps/platform/pdqn.yaml cut to a small budget, the final policy's return over 50
// evaluation episodes clears a threshold far above a random policy's (measured numbers:
// docs/experiments/baselines_platform.md).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "mlps_hps/trainer.h"
#include "test_helpers.h"

namespace mlps_hps {
namespace {

namespace fs = std::filesystem;

constexpr int kPlatformBudget = 6000;  // actions (about 1500 episodes)
constexpr double kThreshold = 0.9;     // Bester et al. 2019: P-DQN 0.96 after 20000 episodes
constexpr double kRandomAtMost = 0.2;  // a uniformly random policy: ~0.1 (measured below)

Experiment platformPdqn() {
  torch::set_num_threads(1);
  Experiment e = loadExperiment((test::kRepoRoot / "config/hps/platform/pdqn.yaml").string(),
                                {"train.progress=false"});
  e.seed = 7;  // not one of the documented evaluation seeds (0 1 2) nor the development ones
  e.train.steps = kPlatformBudget;
  e.train.eval_every = 0;
  e.train.eval_episodes = 50;
  e.train.checkpoint_every = 0;
  return e;
}

TEST(PlatformLearning, PdqnReachesThePublishedLevelOnASmallBudget) {
  const Experiment e = platformPdqn();
  const std::string out =
      (fs::temp_directory_path() / ("platform_pdqn_" + std::to_string(::getpid()))).string();
  fs::remove_all(out);
  Trainer trainer(e, out, false);
  // An untrained agent exploring (epsilon 1: uniformly random actions, its initial parameters
  // with noise), a separate one so that the trainer's run is hps_train's: what must be beaten.
  std::unique_ptr<PamdpAgent> untrained = makeAgent(e, agentContext(e, trainer.env()));
  const EvalResult random = evaluate(trainer.env(), *untrained, 50, 123456, true);
  EXPECT_LT(random.mean_return, kRandomAtMost);
  const EvalResult r = trainer.run();
  // The return, the papers' measure; success (reaching the very end) is not asserted: at this
  // budget a policy may stop on the last platform until the max_steps cut (return ~0.95).
  EXPECT_GE(r.mean_return, kThreshold) << "random policy: " << random.mean_return;
  fs::remove_all(out);
}

}  // namespace
}  // namespace mlps_hps
