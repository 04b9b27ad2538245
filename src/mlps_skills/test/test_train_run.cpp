// mlps_train's run loop (runTraining): the best periodic meta-test is kept as the artifact
// skill_best beside the final skill, and a killed and resumed run keeps the same one; --resume
// and --out refuse what would lose or clobber work; kills during checkpoint saves never restart;
// a restart point (the checkpoint without its replay) carries a run to another machine.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "mlps_sim/common/threads.h"
#include "mlps_skills/artifacts/artifact.h"
#include "mlps_skills/learning/checkpoint_swap.h"
#include "mlps_skills/learning/mlps_trainer.h"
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
  // The wall time in the provenance spans every session of the run: the final skill's is the sum
  // of the `seconds` column (column 20), the iterations before the kill included.
  double csv_seconds = 0;
  {
    std::ifstream in(root / "resumed" / "metrics.csv");
    std::string line;
    std::getline(in, line);
    while (std::getline(in, line)) {
      std::stringstream ss(line);
      std::string c;
      for (int i = 0; i < 20; ++i) std::getline(ss, c, ',');
      csv_seconds += std::stod(c);
    }
  }
  const Artifact final_skill = loadArtifact((root / "resumed" / "skill").string());
  EXPECT_GT(csv_seconds, 0.0);
  EXPECT_NEAR(metric(final_skill, "wall_seconds"), csv_seconds, 1e-3 * csv_seconds);
  EXPECT_GT(metric(again, "wall_seconds"), 0.0);
  for (const auto& name : best.weights.names())
    EXPECT_EQ(again.weights.get(name).data, best.weights.get(name).data) << "tensor " << name;

  // A fresh (not resumed) run into the same directory is refused; with overwrite it drops the
  // earlier run's best.
  TrainRunOptions fresh = straight;
  fresh.out_dir = killed.out_dir;
  fresh.stop_after = 0;
  EXPECT_THROW(runTraining(cfg, fresh), std::runtime_error);
  EXPECT_TRUE(fs::exists(root / "resumed" / "skill_best"));
  fresh.overwrite = true;
  runTraining(cfg, fresh);
  EXPECT_FALSE(fs::exists(root / "resumed" / "skill_best"));
  fs::remove_all(root);
}

// The message of what `run` throws ("" if it does not throw).
template <class F>
std::string thrown(F run) {
  try {
    run();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(TrainRun, ResumeRefusesAnOutWithoutACheckpointNamingIt) {
  const fs::path out = fs::temp_directory_path() / ("mlps_no_ckpt_" + std::to_string(::getpid()));
  fs::remove_all(out);
  TrainRunOptions opt;
  opt.out_dir = out.string();
  opt.progress = false;
  opt.resume = true;
  const std::string what = thrown([&] { runTraining(tinyRun(), opt); });
  EXPECT_NE(what.find("no checkpoint to resume in '" + out.string() + "'"), std::string::npos)
      << what;
  EXPECT_FALSE(fs::exists(out)) << "it trained from scratch, or made the mistyped folder";
  opt.overwrite = true;
  EXPECT_NE(thrown([&] { runTraining(tinyRun(), opt); }).find("exclude each other"),
            std::string::npos);
  fs::remove_all(out);
}

TEST(TrainRun, RerunIntoAFinishedRunIsRefusedUnlessOverwrite) {
  const fs::path out = fs::temp_directory_path() / ("mlps_rerun_" + std::to_string(::getpid()));
  fs::remove_all(out);
  SkillTrainConfig cfg = tinyRun();
  cfg.mlps.iterations = 1;
  TrainRunOptions opt;
  opt.out_dir = out.string();
  opt.progress = false;
  ASSERT_TRUE(runTraining(cfg, opt).completed);
  const auto stamp = fs::last_write_time(out / "skill" / "weights.bin");
  const std::string what = thrown([&] { runTraining(cfg, opt); });
  EXPECT_NE(what.find("'" + out.string() + "' holds a run"), std::string::npos) << what;
  EXPECT_NE(what.find("--overwrite"), std::string::npos) << what;
  EXPECT_EQ(fs::last_write_time(out / "skill" / "weights.bin"), stamp) << "the artifact changed";
  opt.overwrite = true;
  EXPECT_TRUE(runTraining(cfg, opt).completed);
  fs::remove_all(out);
}

long bytesUnder(const fs::path& dir) {
  long n = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) n += static_cast<long>(e.file_size());
  return n;
}

// The machine is lost with the run's checkpoint; what was committed is the restart point. A new
// run from it starts from the very networks and random state of the checkpoint, with every task's
// replay refilled to its old size by the restored policy, and finishes the run's iterations.
TEST(TrainRun, ARestartPointCarriesTheRunToAnotherMachine) {
  torch::set_num_threads(1);
  const fs::path root = fs::temp_directory_path() / ("mlps_restart_" + std::to_string(::getpid()));
  fs::remove_all(root);
  const SkillTrainConfig cfg = tinyRun();
  TrainRunOptions first;
  first.out_dir = (root / "lost").string();
  first.restart_point = (root / "committed").string();
  first.progress = false;
  first.stop_after = 3;
  ASSERT_FALSE(runTraining(cfg, first).completed);
  for (const char* f : {"nets.pt", "state.yaml", "metrics.csv", "skill_best/skill.yaml"})
    EXPECT_TRUE(fs::exists(root / "committed" / f)) << f;
  EXPECT_FALSE(fs::exists(root / "committed" / "replay.bin"));
  EXPECT_LT(bytesUnder(root / "committed"), bytesUnder(root / "lost" / "checkpoint"));

  MlpsTrainer from_checkpoint(cfg), from_restart(cfg);
  from_checkpoint.loadCheckpoint((root / "lost" / "checkpoint").string());
  EXPECT_EQ(from_restart.loadRestartPoint((root / "committed").string()), 3);
  EXPECT_EQ(from_restart.iteration(), 3);
  const WeightFile a = from_checkpoint.exportWeights(), b = from_restart.exportWeights();
  for (const auto& name : a.names()) EXPECT_EQ(b.get(name).data, a.get(name).data) << name;
  // The refill is real collection (counted), as much as the replay held (whole episodes).
  EXPECT_GE(from_restart.refillSteps(), cfg.mlps.train_tasks * cfg.mlps.initial_steps);
  EXPECT_EQ(from_restart.envSteps(), from_checkpoint.envSteps() + from_restart.refillSteps());
  const Artifact best_before = loadArtifact((root / "lost" / "skill_best").string());
  fs::remove_all(root / "lost");

  TrainRunOptions next;
  next.out_dir = (root / "new_machine").string();
  next.resume_from = first.restart_point;
  next.progress = false;
  ASSERT_TRUE(runTraining(cfg, next).completed);
  const auto rows = metaTestRows(root / "new_machine" / "metrics.csv");
  ASSERT_EQ(rows.size(), 6u);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(rows[i].iteration, i + 1);
  // The best skill of the first three iterations came along (a later one may have beaten it).
  const Artifact best_after = loadArtifact((root / "new_machine" / "skill_best").string());
  EXPECT_GE(metric(best_after, "meta_test_success"), metric(best_before, "meta_test_success"));

  // Refused: a folder that is no restart point (named), and --resume with --resume-from.
  next.out_dir = (root / "other").string();
  next.resume_from = (root / "nothing_here").string();
  const std::string what = thrown([&] { runTraining(cfg, next); });
  EXPECT_NE(what.find("'" + next.resume_from + "' is not a restart point"), std::string::npos)
      << what;
  next.resume_from = first.restart_point;
  next.resume = true;
  EXPECT_NE(thrown([&] { runTraining(cfg, next); }).find("exclude each other"), std::string::npos);
  EXPECT_FALSE(fs::exists(root / "other"));
  fs::remove_all(root);
}

// A run killed during a checkpoint save, resumed, and killed during the next save at the same
// step (every step of the swap): a later resume continues from a complete checkpoint at the
// iteration of the last one in place, never from iteration 1, and the killed saves' staged
// checkpoints are removed at the next start.
TEST(TrainRun, TwoKillsDuringCheckpointSavesNeverRestartTheRun) {
  torch::set_num_threads(1);
  SkillTrainConfig cfg = tinyRun();
  cfg.mlps.meta_test.every = 0;  // checkpoints only: faster
  for (int step = 1; step <= 4; ++step) {
    const fs::path out =
        fs::temp_directory_path() /
        ("mlps_two_kills_" + std::to_string(::getpid()) + "_" + std::to_string(step));
    fs::remove_all(out);
    TrainRunOptions opt;
    opt.out_dir = out.string();
    opt.progress = false;
    opt.write_artifact = false;
    opt.stop_after = 2;  // checkpoints at iterations 1 and 2
    ASSERT_FALSE(runTraining(cfg, opt).completed);
    opt.resume = true;
    int in_place = 2;
    for (int kill = 0; kill < 2; ++kill) {
      detail::checkpointFaultHook() = [step](int s) {
        if (s == step) throw std::runtime_error("killed at step " + std::to_string(s));
      };
      EXPECT_NE(thrown([&] { runTraining(cfg, opt); }).find("killed"), std::string::npos);
      detail::checkpointFaultHook() = nullptr;
      // From step 3 on the new checkpoint is in place: the run is one iteration further.
      if (step >= 3) ++in_place;
    }
    opt.stop_after = 0;
    const TrainRunResult r = runTraining(cfg, opt);
    EXPECT_EQ(r.iterations, in_place) << "kills after step " << step;
    for (const auto& e : fs::directory_iterator(out))
      EXPECT_EQ(e.path().filename().string().find("checkpoint.tmp-"), std::string::npos)
          << e.path();
    opt.stop_after = -1;
    EXPECT_TRUE(runTraining(cfg, opt).completed);
    const auto rows = metaTestRows(out / "metrics.csv");
    ASSERT_EQ(rows.size(), 6u) << "kills after step " << step;
    for (int i = 0; i < 6; ++i) EXPECT_EQ(rows[i].iteration, i + 1);
    fs::remove_all(out);
  }
}

}  // namespace
}  // namespace mlps_skills
