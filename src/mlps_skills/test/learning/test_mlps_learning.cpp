// Learning test (CI-sized): MLPS with the `fast` profile of config/skills/point_goal.yaml on the
// point-robot goal (doorway) family must reach the stated meta-test success rate on tasks it was
// not trained on. Deterministic for a given seed (single thread), so it passes or fails reliably.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "mlps_skills/mlps_trainer.h"

namespace mlps_skills {
namespace {

// NOT yet passing (not in `make test`). Measured with the obs-std floor fix (seed 0, 1 thread,
// shared loaded 2 cores): fast profile, 80 iterations: 0.40 (collect success 0.14-0.17 at the
// end, ~3m40 user CPU); same with 100 iterations: 0.00 (unstable, over budget); door_range
// [-5, 5]: 0.45; door_range [-5, 5] + door_width 4: 0.35 (~3m15 user CPU each). Before the fix the
// previous engineer measured 0.0-0.1. Set kMinSuccess below what the fixed seed reaches with margin.
constexpr double kMinSuccess = 0.5;

std::string configPath() {
  namespace fs = std::filesystem;
  // test/learning -> test -> src/mlps_skills -> src -> workspace root
  return (fs::path(__FILE__).parent_path() / ".." / ".." / ".." / ".." / "config" / "skills" /
          "point_goal.yaml").lexically_normal().string();
}

TEST(MlpsLearning, PointGoalFastProfileReachesMetaTestSuccess) {
  torch::set_num_threads(1);
  SkillTrainConfig cfg = readSkillTrainConfig(configPath(), "fast");
  const auto t0 = std::chrono::steady_clock::now();
  MlpsTrainer trainer(cfg);
  trainer.initialize();
  double collect_success = 0;
  int smooth_iters = 0;
  while (!trainer.finished()) {
    IterationMetrics im = trainer.iterate();
    collect_success += im.collect_success;
    smooth_iters += im.dtw_active ? 1 : 0;
    if (im.iteration % 10 == 0) {
      std::printf("[ learning ] it %d: collect success %.2f (mean of last 10), q %.1f, "
                  "smoothness on in %d of them\n",
                  im.iteration, collect_success / 10, im.sac.q_mean, smooth_iters);
      std::fflush(stdout);
      collect_success = 0;
      smooth_iters = 0;
    }
  }
  MetaTestResult r = trainer.metaTest(trainer.sampleTasks(20, 2024), 99);
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("[ learning ] %d iterations, %ld env steps, %ld gradient steps, %.0f s: meta-test "
              "success %.2f, return %.1f on 20 unseen tasks\n",
              trainer.iteration(), trainer.envSteps(), trainer.trainSteps(), secs, r.success_rate,
              r.mean_return);
  // An untrained policy scores 0 here (it never passes the door and reaches the goal).
  EXPECT_GE(r.success_rate, kMinSuccess);
  // The posterior must depend on the task: z differs between doors far apart.
  double spread = 0;
  for (const auto& t : r.tasks) spread = std::max(spread, std::abs(t.z[0] - r.tasks[0].z[0]));
  EXPECT_GT(spread, 0.1);
}

}  // namespace
}  // namespace mlps_skills
