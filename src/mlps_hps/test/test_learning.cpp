// The learning test: HPS on the 2-door point course with scripted skills reaches the known
// optimum (both barriers in 2 decisions: return 110, success 1) within the stated budget.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "mlps_hps/trainer.h"
#include "test_helpers.h"

namespace mlps_hps {
namespace {

namespace fs = std::filesystem;

constexpr int kBudget = 1500;  // high-level steps

TEST(HpsLearning, SolvesTheTwoDoorCourseWithinBudget) {
  Experiment e = test::experiment();
  e.train.steps = kBudget;
  const std::string out = (fs::temp_directory_path() / ("hps_learn_" + std::to_string(::getpid()))).string();
  Trainer trainer(e, out, false);
  EvalResult r = trainer.run();
  EXPECT_DOUBLE_EQ(r.success_rate, 1.0);
  EXPECT_NEAR(r.mean_return, 110.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.mean_decisions, 2.0);  // the optimum: one doorway call per barrier
  EXPECT_TRUE(fs::exists(fs::path(out) / "artifact" / "hps.yaml"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "progress.csv"));
  fs::remove_all(out);
}

TEST(HpsLearning, ResumeFromACheckpointIsExact) {
  Experiment e = test::experiment();
  e.agent["hidden"] = std::vector<int>{32, 32};
  e.train.steps = 240;
  e.train.start_steps = 32;
  e.train.batch_size = 32;
  e.train.checkpoint_every = 100;
  e.train.eval_every = 100;
  const fs::path base = fs::temp_directory_path() / ("hps_resume_" + std::to_string(::getpid()));
  const std::string a = (base / "a").string(), b = (base / "b").string();
  Trainer(e, a, false).run();
  {
    Trainer first(e, b, false);
    first.run(150);  // stops after 150 steps; the last checkpoint is earlier
  }
  Trainer(e, b, true).run();
  auto read = [](const fs::path& p) {
    std::ifstream in(p);
    return std::string(std::istreambuf_iterator<char>(in), {});
  };
  const std::string pa = read(fs::path(a) / "progress.csv");
  EXPECT_GT(std::count(pa.begin(), pa.end(), '\n'), 20);
  EXPECT_EQ(pa, read(fs::path(b) / "progress.csv"));
  EXPECT_EQ(read(fs::path(a) / "eval.csv"), read(fs::path(b) / "eval.csv"));
  fs::remove_all(base);
}

}  // namespace
}  // namespace mlps_hps
