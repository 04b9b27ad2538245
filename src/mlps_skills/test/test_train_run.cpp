// mlps_train's run loop (runTraining): the best periodic meta-test is kept as the artifact
// skill_best beside the final skill, and a killed and resumed run keeps the same one.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "mlps_sim/common/threads.h"
#include "mlps_skills/artifacts/artifact.h"
#include "mlps_skills/learning/train_run.h"
#include "mlps_skills/mlps_config.h"

namespace mlps_skills {
namespace {

namespace fs = std::filesystem;

SkillTrainConfig tinyRun() {
  return readSkillTrainConfigString(
      "robot: point\nfamily: goal\nfamily_config: {horizon: 60}\n"
      "mlps: {train_tasks: 4, meta_batch: 3, embedding_batch: 16, encoder_hidden: [16, 16],"
      " hidden: [16, 16], batch_size: 16, iterations: 6, initial_steps: 60,"
      " tasks_per_iteration: 2, steps_prior: 30, steps_extra_posterior: 30, train_steps: 5,"
      " replay_capacity: 2000, checkpoint_every: 1, seed: 3,"
      " meta_test: {tasks: 3, every: 1}, bounds: {repeats: 1}}");
}

struct MetaTestRow {
  int iteration;
  double success, ret;
};

std::vector<MetaTestRow> metaTestRows(const fs::path& csv) {
  std::ifstream in(csv);
  std::string line;
  std::getline(in, line);  // header: meta_return and meta_success are columns 18 and 19
  std::vector<MetaTestRow> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    rows.push_back({std::stoi(cells.at(0)), std::stod(cells.at(18)), std::stod(cells.at(17))});
  }
  return rows;
}

double metric(const Artifact& a, const std::string& key) {
  const auto it = a.meta.provenance.metrics.find(key);
  return it == a.meta.provenance.metrics.end() ? NAN : it->second;
}

TEST(TrainRun, KeepsTheBestPeriodicMetaTestAsSkillBestAndAResumeKeepsTheSameOne) {
  torch::set_num_threads(1);
  const fs::path root =
      fs::temp_directory_path() / ("mlps_train_run_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const SkillTrainConfig cfg = tinyRun();

  TrainRunOptions straight;
  straight.out_dir = (root / "straight").string();
  straight.progress = false;
  ASSERT_TRUE(runTraining(cfg, straight).completed);

  // The expected best from the CSV: highest success, then highest return, the earliest on a tie.
  const auto rows = metaTestRows(root / "straight" / "metrics.csv");
  ASSERT_EQ(rows.size(), 6u);
  MetaTestRow expected = rows.front();
  for (const auto& r : rows)
    if (r.success > expected.success || (r.success == expected.success && r.ret > expected.ret))
      expected = r;
  const Artifact best = loadArtifact((root / "straight" / "skill_best").string());
  EXPECT_EQ(metric(best, "iteration"), expected.iteration);
  EXPECT_NEAR(metric(best, "meta_test_success"), expected.success, 1e-6);
  EXPECT_NEAR(metric(best, "meta_test_return"), expected.ret, 1e-4 * (1 + std::abs(expected.ret)));
  EXPECT_EQ(metric(best, "meta_test_tasks"), 3);
  EXPECT_EQ(best.meta.bounds.lower.size(), 2u) << "the best artifact carries its own bounds";
  // Which BLAS kernels trained it: a seed's floats differ between kernel sets.
  EXPECT_EQ(best.meta.provenance.blas_core, mlps_sim::blasCoreName());
  EXPECT_FALSE(best.meta.provenance.blas_core.empty());
  EXPECT_EQ(metric(loadArtifact((root / "straight" / "skill").string()), "iteration"), 6);

  // Killed after 2 iterations, then resumed: the same best artifact, weight for weight.
  TrainRunOptions killed = straight;
  killed.out_dir = (root / "resumed").string();
  killed.stop_after = 2;
  EXPECT_FALSE(runTraining(cfg, killed).completed);
  TrainRunOptions resumed = killed;
  resumed.stop_after = -1;
  resumed.resume = true;
  ASSERT_TRUE(runTraining(cfg, resumed).completed);
  const Artifact again = loadArtifact((root / "resumed" / "skill_best").string());
  EXPECT_EQ(metric(again, "iteration"), metric(best, "iteration"));
  for (const auto& name : best.weights.names())
    EXPECT_EQ(again.weights.get(name).data, best.weights.get(name).data) << "tensor " << name;

  // A fresh (not resumed) run into the same directory drops the earlier run's best.
  TrainRunOptions fresh = straight;
  fresh.out_dir = killed.out_dir;
  fresh.stop_after = 0;
  runTraining(cfg, fresh);
  EXPECT_FALSE(fs::exists(root / "resumed" / "skill_best"));
  fs::remove_all(root);
}

}  // namespace
}  // namespace mlps_skills
