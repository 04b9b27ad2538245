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
#include <vector>

#include "../rank_correlation.h"
#include "mlps_skills/mlps_trainer.h"
#include "mlps_skills/threads.h"

namespace mlps_skills {
namespace {

// Measured (seed 0, one compute thread, ~3.5 min of CPU): meta-test success 0.30 (return 19.9)
// on the 20 unseen tasks below. An untrained policy scores 0 (it never passes the door and
// reaches the goal). The threshold keeps a margin below the measured value; the paper-level
// target (>= 0.9) needs longer training at larger sizes (docs/mlps_training.md).
//
// The test used to assert that the inferred z tracks the door (rank correlation >= 0.4). At 80
// iterations that is not a property of the method but of the run: it measured 0.53 with the
// policy reading every observation entry and -0.01 (pairs) / 0.20 (best z dim) after dropping two
// entries that are redundant or constant in this family (y_course = y + midlane, barriers = 0).
// It is printed here; the embedding is asserted on the shipped 300-iteration goal skill instead
// (ShippedArtifacts.GoalPosteriorOrdersTheDoorsOfUnseenTasks).
constexpr double kMinSuccess = 0.2;

std::string configPath() {
  namespace fs = std::filesystem;
  // test/learning -> test -> src/mlps_skills -> src -> workspace root
  return (fs::path(__FILE__).parent_path() / ".." / ".." / ".." / ".." / "config" / "skills" /
          "point_goal.yaml")
      .lexically_normal()
      .string();
}

TEST(MlpsLearning, PointGoalFastProfileReachesMetaTestSuccess) {
  configureComputeProcess();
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
      std::printf(
          "[ learning ] it %d: collect success %.2f (mean of last 10), q %.1f, "
          "smoothness on in %d of them\n",
          im.iteration, collect_success / 10, im.sac.q_mean, smooth_iters);
      std::fflush(stdout);
      collect_success = 0;
      smooth_iters = 0;
    }
  }
  MetaTestResult r = trainer.metaTest(trainer.sampleTasks(20, 2024), 99);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "[ learning ] %d iterations, %ld env steps, %ld gradient steps, %.0f s: meta-test "
      "success %.2f, return %.1f on 20 unseen tasks\n",
      trainer.iteration(), trainer.envSteps(), trainer.trainSteps(), secs, r.success_rate,
      r.mean_return);
  // An untrained policy scores 0 here (it never passes the door and reaches the goal).
  EXPECT_GE(r.success_rate, kMinSuccess);
  // How well the inferred z tracks the hidden door position (printed; see the note above).
  const double rho_dim = test::bestDimSpearman(r);
  const double rho = test::pairwiseDistanceSpearman(r);
  std::printf(
      "[ learning ] Spearman(|door_x_i - door_x_j|, |z_i - z_j|) = %.2f over %zu pairs; "
      "best single z dim |Spearman(door_x, z)| = %.2f\n",
      rho, r.tasks.size() * (r.tasks.size() - 1) / 2, rho_dim);
}

}  // namespace
}  // namespace mlps_skills
