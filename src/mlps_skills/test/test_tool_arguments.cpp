// mlps_eval validates every argument before any work: a value out of range, or one that does
// not fit the artifact, exits non-zero at once, naming the flag and what is allowed, with no
// rollout run (no "task i" or "meta-test:" line printed).
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <string>

#include "repo_root.h"

namespace mlps_skills {
namespace {

struct EvalRun {
  int status = -1;  // exit status
  std::string output;
  double seconds = 0;
};

EvalRun runEval(const std::string& args) {
  const std::string cmd = std::string(MLPS_EVAL_BIN) + " " + args + " 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  EvalRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf;
  size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.output.append(buf.data(), n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

std::string artifact(const std::string& name) {
  return (test::kRepoRoot / "artifacts" / "point" / name).string();
}

void expectRefusedAtOnce(const std::string& args, const std::string& flag,
                         const std::string& allowed) {
  SCOPED_TRACE(args);
  const EvalRun r = runEval(args);
  EXPECT_NE(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(flag), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(allowed), std::string::npos) << r.output;
  EXPECT_EQ(r.output.find("meta-test:"), std::string::npos) << "rollouts ran:\n" << r.output;
  EXPECT_EQ(r.output.find("task 0 "), std::string::npos) << "rollouts ran:\n" << r.output;
  // A meta-test of the shipped goal skill takes seconds; a refusal is torch's start-up.
  EXPECT_LT(r.seconds, 30.0);
}

TEST(MlpsEvalArguments, OutOfRangeValuesAreRefusedBeforeAnyRollout) {
  const std::string goal = " --artifact " + artifact("goal");
  // bounds.percent's range in the training config is [90, 99.999].
  expectRefusedAtOnce(goal + " --percent 50", "--percent '50'", "[90, 99.999]");
  expectRefusedAtOnce(goal + " --bounds --percent 50", "--percent '50'", "[90, 99.999]");
  expectRefusedAtOnce(goal + " --percent 100", "--percent '100'", "[90, 99.999]");
  expectRefusedAtOnce(goal + " --tasks 200000", "--tasks '200000'", "[0, 100000]");
  expectRefusedAtOnce(goal + " --episodes 5000", "--episodes '5000'", "[1, 1000]");
  expectRefusedAtOnce(goal + " --repeats 0", "--repeats '0'", "[1, 1000]");
  expectRefusedAtOnce(goal + " --sweep -1", "--sweep '-1'", "[0, 1000]");
}

TEST(MlpsEvalArguments, ArgumentsThatDoNotFitTheArtifactAreRefusedBeforeAnyRollout) {
  expectRefusedAtOnce("--artifact " + artifact("box") + " --sweep 3", "--sweep",
                      "needs a parameterized skill");
  expectRefusedAtOnce("--artifact " + artifact("goal") + " --z-csv /tmp/z.csv", "--z-csv",
                      "needs --bounds or --write-bounds");
  expectRefusedAtOnce("--artifact " + artifact("box") + " --smoothness", "--smoothness",
                      "needs a parameterized skill");
}

// --family-set changes the stored family config for the call: a key the family does not have is
// refused naming it, before any rollout; a valid one changes the tasks drawn.
TEST(MlpsEvalArguments, FamilySetOverridesTheStoredFamilyConfig) {
  const std::string goal = " --artifact " + artifact("goal");
  expectRefusedAtOnce(goal + " --family-set no_such_key=1", "--family-set", "no_such_key");
  expectRefusedAtOnce(goal + " --family-set 'door_range=[5, 1]'", "--family-set", "door_range");
  const EvalRun r = runEval(goal + " --tasks 3 --family-set 'door_range=[4.0, 4.0]'");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(r.output.find("door_x=-"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("door_x=4.000"), std::string::npos) << r.output;
}

TEST(MlpsEvalArguments, AValidCallStillRuns) {
  const EvalRun r = runEval("--artifact " + artifact("goal") + " --tasks 2 --percent 95");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("meta-test: 2 tasks"), std::string::npos) << r.output;
}

TEST(MlpsEvalArguments, SmoothnessPrintsTheLossOverEveryPairOfTasks) {
  const EvalRun r = runEval("--artifact " + artifact("goal") + " --tasks 4 --smoothness");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("smoothness: 4 tasks"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("6 pairs, normalized loss"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace mlps_skills
