// The checkpoint swap (learning/checkpoint_swap.h) and the run directory rules (run_dir.h): a
// save killed at any step, then the next save killed at any step, always leaves a complete
// checkpoint, never an older one than the last resumable; temporaries of killed saves go.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "mlps_skills/learning/checkpoint_swap.h"
#include "mlps_skills/learning/run_dir.h"

namespace mlps_skills {
namespace {

namespace fs = std::filesystem;

struct Killed : std::runtime_error {
  Killed() : std::runtime_error("killed") {}
};

// Stands for a kill after step `at` of the next commits (0: none).
struct FaultAt {
  explicit FaultAt(int at) {
    detail::checkpointFaultHook() = [at](int step) {
      if (step == at) throw Killed();
    };
  }
  ~FaultAt() { detail::checkpointFaultHook() = nullptr; }
};

const std::vector<std::string> kFiles = {"state", "data"};

// Saves checkpoint `version` into dir; true if the save got through every step.
bool save(const fs::path& dir, int version, int kill_at) {
  const FaultAt fault(kill_at);
  const fs::path staged = stageCheckpoint(dir.string());
  std::ofstream(staged / "data") << "payload " << version << "\n";
  std::ofstream(staged / "state") << version << "\n";
  try {
    commitCheckpoint(staged.string(), dir.string(), kFiles);
    return true;
  } catch (const Killed&) {
    return false;
  }
}

// The version of the checkpoint a resume finds (-1: none).
int resumable(const fs::path& dir) {
  const FoundCheckpoint f = findCheckpoint(dir.string(), kFiles);
  if (f.dir.empty()) return -1;
  EXPECT_EQ(f.note.empty(), f.dir == dir.string()) << f.note;
  std::ifstream in(fs::path(f.dir) / "state");
  int v = -1;
  in >> v;
  return v;
}

struct TmpDir {
  fs::path path = fs::temp_directory_path() / ("ckpt_swap_" + std::to_string(::getpid()));
  TmpDir() { fs::remove_all(path); }
  ~TmpDir() { fs::remove_all(path); }
};

TEST(CheckpointSwap, TwoKillsInARowAtAnyStepLeaveACompleteCheckpoint) {
  for (int first = 1; first <= 4; ++first) {
    for (int second = 0; second <= 4; ++second) {
      TmpDir tmp;
      fs::create_directories(tmp.path);
      const fs::path ckpt = tmp.path / "checkpoint";
      ASSERT_TRUE(save(ckpt, 1, 0));
      const bool got_through = save(ckpt, 2, first);
      EXPECT_EQ(got_through, false);
      const int after_first = resumable(ckpt);
      // Killed once: version 2 once it is in place (step 3), else version 1, never nothing.
      EXPECT_EQ(after_first, first >= 3 ? 2 : 1) << "kill after step " << first;
      // The resumed run saves again and is killed again.
      const bool done = save(ckpt, 3, second);
      const int after_second = resumable(ckpt);
      EXPECT_GE(after_second, after_first)
          << "kills after steps " << first << ", " << second << ": went back";
      EXPECT_EQ(after_second, second == 0 || second >= 3 ? 3 : after_first)
          << "kills after steps " << first << ", " << second;
      EXPECT_EQ(done, second == 0);
    }
  }
}

TEST(CheckpointSwap, FallsBackToPrevWhenTheCheckpointIsIncompleteAndSaysSo) {
  TmpDir tmp;
  fs::create_directories(tmp.path);
  const fs::path ckpt = tmp.path / "checkpoint";
  ASSERT_TRUE(save(ckpt, 1, 0));
  ASSERT_FALSE(save(ckpt, 2, 2));  // killed with checkpoint/ renamed to checkpoint.prev/
  fs::create_directories(ckpt);
  std::ofstream(ckpt / "state") << "9\n";  // a half-written checkpoint/: no data file
  const FoundCheckpoint f = findCheckpoint(ckpt.string(), kFiles);
  EXPECT_EQ(f.dir, ckpt.string() + ".prev");
  EXPECT_NE(f.note.find("is incomplete"), std::string::npos) << f.note;
  EXPECT_NE(f.note.find(ckpt.string() + ".prev"), std::string::npos) << f.note;
  // The next save replaces the incomplete one and keeps .prev until it is in place.
  ASSERT_TRUE(save(ckpt, 3, 0));
  EXPECT_EQ(resumable(ckpt), 3);
  EXPECT_FALSE(fs::exists(ckpt.string() + ".prev"));
  EXPECT_TRUE(findCheckpoint((tmp.path / "none").string(), kFiles).dir.empty());
}

TEST(RunDir, StaleTemporariesAreRemovedAndAMovedAsideArtifactRestored) {
  TmpDir tmp;
  fs::create_directories(tmp.path / "checkpoint.tmp-123-0");
  fs::create_directories(tmp.path / "skill.tmp-abc");
  fs::create_directories(tmp.path / "skill_best.old-def");  // skill_best itself is missing
  std::ofstream(tmp.path / "skill_best.old-def" / "skill.yaml") << "name: x\n";
  fs::create_directories(tmp.path / "skill");
  fs::create_directories(tmp.path / "skill.old-ghi");  // skill exists: a leftover
  fs::create_directories(tmp.path / "checkpoint");
  const auto log = cleanStaleTemporaries(tmp.path.string(), {"skill", "skill_best"});
  EXPECT_EQ(log.size(), 4u);
  for (const char* gone :
       {"checkpoint.tmp-123-0", "skill.tmp-abc", "skill_best.old-def", "skill.old-ghi"})
    EXPECT_FALSE(fs::exists(tmp.path / gone)) << gone;
  EXPECT_TRUE(fs::exists(tmp.path / "skill_best" / "skill.yaml"));
  EXPECT_TRUE(fs::exists(tmp.path / "checkpoint"));
  std::string all;
  for (const auto& l : log) all += l + "\n";
  EXPECT_NE(all.find("restored"), std::string::npos) << all;
  EXPECT_NE(all.find("checkpoint.tmp-123-0"), std::string::npos) << all;
}

TEST(RunDir, AFreshStartRefusesARunNamingTheFolderUnlessOverwrite) {
  TmpDir tmp;
  fs::create_directories(tmp.path / "checkpoint");
  std::ofstream(tmp.path / "metrics.csv") << "iteration\n";
  std::ofstream(tmp.path / "notes.txt") << "mine\n";
  const std::vector<std::string> outputs = {"metrics.csv", "checkpoint", "skill"};
  try {
    claimRunDir(tmp.path.string(), outputs, false, "mlps_train");
    FAIL() << "a run was clobbered";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("'" + tmp.path.string() + "'"), std::string::npos) << what;
    EXPECT_NE(what.find("metrics.csv, checkpoint"), std::string::npos) << what;
    EXPECT_NE(what.find("--overwrite"), std::string::npos) << what;
  }
  EXPECT_TRUE(fs::exists(tmp.path / "metrics.csv"));
  EXPECT_EQ(claimRunDir(tmp.path.string(), outputs, true, "mlps_train").size(), 2u);
  EXPECT_FALSE(fs::exists(tmp.path / "metrics.csv"));
  EXPECT_FALSE(fs::exists(tmp.path / "checkpoint"));
  EXPECT_TRUE(fs::exists(tmp.path / "notes.txt")) << "only the run's own outputs go";
  EXPECT_TRUE(claimRunDir(tmp.path.string(), outputs, false, "mlps_train").empty());
}

}  // namespace
}  // namespace mlps_skills
