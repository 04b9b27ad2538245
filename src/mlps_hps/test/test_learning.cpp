// The learning test: HPS on the 2-door point course with scripted skills reaches the known
// optimum (both barriers in 2 decisions: return 110, success 1) within the stated budget.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "mlps_hps/trainer.h"
#include "test_helpers.h"

namespace mlps_hps {
namespace {

namespace fs = std::filesystem;

constexpr int kBudget = 1500;  // high-level steps

TEST(HpsLearning, SolvesTheTwoDoorCourseWithinBudget) {
  Experiment e = test::experiment();
  e.train.steps = kBudget;
  const std::string out =
      (fs::temp_directory_path() / ("hps_learn_" + std::to_string(::getpid()))).string();
  fs::remove_all(out);  // a fresh run refuses a directory that holds one
  Trainer trainer(e, out, false);
  EvalResult r = trainer.run();
  EXPECT_DOUBLE_EQ(r.success_rate, 1.0);
  EXPECT_NEAR(r.mean_return, 110.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.mean_decisions, 2.0);  // the optimum: one doorway call per barrier
  EXPECT_TRUE(fs::exists(fs::path(out) / "artifact" / "hps.yaml"));
  EXPECT_TRUE(fs::exists(fs::path(out) / "progress.csv"));
  // The best evaluated policy is kept beside the last one, with its evaluation.
  EXPECT_TRUE(fs::exists(fs::path(out) / "artifact_best" / "weights.pt"));
  std::ifstream best(fs::path(out) / "artifact_best" / "evaluation.txt");
  const std::string text(std::istreambuf_iterator<char>(best), {});
  EXPECT_NE(text.find("success_rate 1\n"), std::string::npos) << text;
  fs::remove_all(out);
}

// The two-door experiment with small nets and batches (width), for the resume tests.
Experiment smallRun(int width, int steps, int checkpoint_every, int eval_every) {
  Experiment e = test::experiment();
  e.agent["hidden"] = std::vector<int>{width, width};
  e.train.steps = steps;
  e.train.start_steps = width;
  e.train.batch_size = width;
  e.train.checkpoint_every = checkpoint_every;
  e.train.eval_every = eval_every;
  return e;
}

TEST(HpsLearning, ResumeFromACheckpointIsExact) {
  const Experiment e = smallRun(32, 240, 100, 100);
  const fs::path base = fs::temp_directory_path() / ("hps_resume_" + std::to_string(::getpid()));
  const std::string a = (base / "a").string(), b = (base / "b").string();
  fs::remove_all(base);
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
  const std::string best = read(fs::path(a) / "artifact_best" / "evaluation.txt");
  EXPECT_NE(best.find("high_level_steps"), std::string::npos);
  EXPECT_EQ(best, read(fs::path(b) / "artifact_best" / "evaluation.txt"));
  fs::remove_all(base);
}

TEST(HpsLearning, ResumeRefusesAChangedExperimentNamingTheKeyUnlessAllowed) {
  const Experiment e = smallRun(16, 60, 50, 0);
  const fs::path out = fs::temp_directory_path() / ("hps_resume_cfg_" + std::to_string(::getpid()));
  fs::remove_all(out);
  Trainer(e, out.string(), false).run();
  // More steps, and their setting as written: a resume (hps_train --steps, or the file edited).
  // A copied Experiment shares its YAML nodes, so the copies edited here are bound to clones.
  Experiment longer = e;
  longer.raw.reset(YAML::Clone(e.raw));
  longer.train.steps = 80;
  longer.raw["train"]["steps"] = 80;
  EXPECT_NO_THROW(Trainer(longer, out.string(), true));
  // Another discount (the agent map as parsed) or another seed: refused, naming the key and values.
  Experiment other = e;
  other.agent.reset(YAML::Clone(e.agent));
  other.raw.reset(YAML::Clone(e.raw));
  other.agent["gamma"] = 0.5;
  other.raw["seed"] = 3;
  try {
    Trainer(other, out.string(), true);
    ADD_FAILURE() << "a changed experiment resumed silently";
  } catch (const std::runtime_error& ex) {
    const std::string what = ex.what();
    EXPECT_NE(what.find("agent.gamma: (unset) -> 0.5"), std::string::npos) << what;
    EXPECT_NE(what.find("seed: 0 -> 3"), std::string::npos) << what;
  }
  // Allowed explicitly: it continues from the checkpoint and records what changed.
  Trainer allowed(other, out.string(), true, true);
  EXPECT_GE(allowed.steps(), 60);  // the final checkpoint's
  EXPECT_NE(allowed.changedSettings().find("agent.gamma"), std::string::npos);
  std::ifstream log(out / "resume_changes.txt");
  const std::string text(std::istreambuf_iterator<char>(log), {});
  EXPECT_NE(text.find("high_level_steps " + std::to_string(allowed.steps()) +
                      ": agent.gamma: (unset) -> 0.5"),
            std::string::npos)
      << text;
  fs::remove_all(out);
}

TEST(HpsLearning, TrainingEpisodesUseTheTrainingHorizonAndEvaluationsTheTaskOne) {
  Experiment e = test::experiment();  // tpamdp.max_decisions 4
  e.train.max_decisions = 9;
  e.train.steps = 200;
  e.train.start_steps = 1000;  // no updates: the agent acts from its initial networks
  e.train.eval_every = 100;
  e.train.eval_episodes = 3;
  const fs::path out = fs::temp_directory_path() / ("hps_horizon_" + std::to_string(::getpid()));
  fs::remove_all(out);
  Trainer trainer(e, out.string(), false);
  EXPECT_EQ(trainer.trainingTpamdp().config().max_decisions, 9);
  EXPECT_EQ(trainer.tpamdp().config().max_decisions, 4);
  trainer.run();
  auto maxColumn = [](const fs::path& csv, int column) {
    std::ifstream in(csv);
    std::string line;
    std::getline(in, line);  // header
    double m = 0;
    while (std::getline(in, line)) {
      std::stringstream row(line);
      std::string cell;
      for (int c = 0; c <= column; ++c) std::getline(row, cell, ',');
      m = std::max(m, std::stod(cell));
    }
    return m;
  };
  // progress.csv column 5 = decisions of a training episode; eval.csv column 4 = mean decisions.
  // An untrained agent fails calls, so its training episodes run past 4 decisions.
  EXPECT_GT(maxColumn(out / "progress.csv", 5), 4.0);
  EXPECT_LE(maxColumn(out / "progress.csv", 5), 9.0);
  EXPECT_LE(maxColumn(out / "eval.csv", 4), 4.0);
  fs::remove_all(out);
}

}  // namespace
}  // namespace mlps_hps
