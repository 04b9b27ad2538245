// hps_train's run directory: --resume refuses an --out without a checkpoint, a fresh start
// refuses one that holds a run (unless overwrite), kills during checkpoint saves never restart
// the run, and a resumed finished run does not evaluate (and log) again.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "mlps_hps/trainer.h"
#include "mlps_skills/learning/checkpoint_swap.h"
#include "test_helpers.h"

namespace mlps_hps {
namespace {

namespace fs = std::filesystem;

// The two-door experiment with small nets: 60 steps, a checkpoint every 20, no periodic eval.
Experiment tinyRun() {
  Experiment e = test::experiment();
  e.agent["hidden"] = std::vector<int>{16, 16};
  e.train.steps = 60;
  e.train.start_steps = 16;
  e.train.batch_size = 16;
  e.train.checkpoint_every = 20;
  e.train.eval_every = 0;
  return e;
}

fs::path freshDir(const std::string& name) {
  const fs::path out = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(out);
  return out;
}

std::string read(const fs::path& p) {
  std::ifstream in(p);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

template <class F>
std::string thrown(F run) {
  try {
    run();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(HpsRunDir, ResumeRefusesAnOutWithoutACheckpointNamingIt) {
  const fs::path out = freshDir("hps_no_ckpt");
  const std::string what = thrown([&] { Trainer(tinyRun(), out.string(), true); });
  EXPECT_NE(what.find("no checkpoint to resume in '" + out.string() + "'"), std::string::npos)
      << what;
  EXPECT_FALSE(fs::exists(out)) << "it trained from scratch, or made the mistyped folder";
  fs::remove_all(out);
}

TEST(HpsRunDir, AResumedFinishedRunDoesNotAppendItsFinalEvaluationAgain) {
  const fs::path out = freshDir("hps_finished");
  Trainer(tinyRun(), out.string(), false).run();
  const std::string eval = read(out / "eval.csv");
  ASSERT_EQ(std::count(eval.begin(), eval.end(), '\n'), 2) << eval;  // header + final row
  fs::remove_all(out / "artifact");  // as if killed right after the final checkpoint
  Trainer resumed(tinyRun(), out.string(), true);
  const EvalResult r = resumed.run();
  EXPECT_EQ(read(out / "eval.csv"), eval);
  EXPECT_TRUE(fs::exists(out / "artifact" / "weights.pt")) << "the artifact is written again";
  EXPECT_EQ(resumed.steps(), 60);
  EXPECT_GT(r.mean_decisions, 0) << "the final evaluation comes from the checkpoint";
  // A fresh start into the finished run: refused, the run untouched; with overwrite it restarts.
  const std::string what = thrown([&] { Trainer(tinyRun(), out.string(), false); });
  EXPECT_NE(what.find("'" + out.string() + "' holds a run"), std::string::npos) << what;
  EXPECT_EQ(read(out / "eval.csv"), eval);
  Trainer over(tinyRun(), out.string(), false, false, /*overwrite=*/true);
  EXPECT_EQ(over.steps(), 0);
  EXPECT_FALSE(fs::exists(out / "eval.csv"));
  EXPECT_FALSE(fs::exists(out / "checkpoint"));
  fs::remove_all(out);
}

// Killed during a checkpoint save at each step of the swap, resumed, killed again at the same
// step: the next resume starts at the last checkpoint in place, not at step 0.
TEST(HpsRunDir, TwoKillsDuringCheckpointSavesNeverRestartTheRun) {
  for (int step = 1; step <= 4; ++step) {
    const fs::path out = freshDir("hps_two_kills_" + std::to_string(step));
    Trainer(tinyRun(), out.string(), false).run(25);  // a checkpoint at the first episode end >= 20
    const int64_t first = Trainer(tinyRun(), out.string(), true).steps();
    ASSERT_GE(first, 20);
    int64_t in_place = first;
    for (int kill = 0; kill < 2; ++kill) {
      mlps_skills::detail::checkpointFaultHook() = [step](int s) {
        if (s == step) throw std::runtime_error("killed");
      };
      Trainer t(tinyRun(), out.string(), true);
      EXPECT_EQ(thrown([&] { t.run(); }), "killed");
      mlps_skills::detail::checkpointFaultHook() = nullptr;
      if (step >= 3) in_place = t.steps();  // the new checkpoint got in place before the kill
    }
    const Trainer again(tinyRun(), out.string(), true);
    EXPECT_EQ(again.steps(), in_place) << "kills after step " << step;
    EXPECT_GT(again.steps(), 0);
    for (const auto& e : fs::directory_iterator(out))
      EXPECT_EQ(e.path().filename().string().find("checkpoint.tmp-"), std::string::npos)
          << e.path();
    fs::remove_all(out);
  }
}

}  // namespace
}  // namespace mlps_hps
