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

#include "mlps_skills/mlps_trainer.h"
#include "mlps_skills/threads.h"

namespace mlps_skills {
namespace {

// Measured (seed 0, one compute thread, 3m14s of CPU): meta-test success 0.30 (return 23.9) on the
// 20 unseen tasks below, |Spearman(door_x, z)| 0.53. An untrained policy scores 0 (it never passes
// the door and reaches the goal) and its z does not depend on the task. The thresholds keep a
// margin below the measured values; the paper-level target (>= 0.9) needs longer training at
// larger sizes (docs/mlps_training.md).
constexpr double kMinSuccess = 0.2;
constexpr double kMinRankCorrelation = 0.4;

// Spearman rank correlation (no ties expected: continuous values).
double spearman(const std::vector<double>& a, const std::vector<double>& b) {
  auto ranks = [](const std::vector<double>& v) {
    std::vector<size_t> idx(v.size());
    for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
    std::sort(idx.begin(), idx.end(), [&](size_t x, size_t y) { return v[x] < v[y]; });
    std::vector<double> r(v.size());
    for (size_t i = 0; i < idx.size(); ++i) r[idx[i]] = static_cast<double>(i);
    return r;
  };
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double n = static_cast<double>(a.size()), mean = (n - 1) / 2;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < ra.size(); ++i) {
    sab += (ra[i] - mean) * (rb[i] - mean);
    saa += (ra[i] - mean) * (ra[i] - mean);
    sbb += (rb[i] - mean) * (rb[i] - mean);
  }
  return sab / std::sqrt(saa * sbb);
}

std::string configPath() {
  namespace fs = std::filesystem;
  // test/learning -> test -> src/mlps_skills -> src -> workspace root
  return (fs::path(__FILE__).parent_path() / ".." / ".." / ".." / ".." / "config" / "skills" /
          "point_goal.yaml").lexically_normal().string();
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
  // The inferred z must track the hidden door position (the paper's embedding figure as a number).
  std::vector<double> door, z0, z1;
  for (const auto& t : r.tasks) {
    door.push_back(t.params[0]);
    z0.push_back(t.z[0]);
    z1.push_back(t.z[1]);
  }
  const double rho = std::max(std::abs(spearman(door, z0)), std::abs(spearman(door, z1)));
  std::printf("[ learning ] |Spearman(door_x, z)| = %.2f (best z dim)\n", rho);
  EXPECT_GE(rho, kMinRankCorrelation);
}

}  // namespace
}  // namespace mlps_skills
