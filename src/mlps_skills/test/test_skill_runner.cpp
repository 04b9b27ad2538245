// SkillRunner core: goal validation (what skill_server answers REJECTED, with which message),
// z clipping, and the outcome of a call (SUCCEEDED / TIMED_OUT / FAILED / PREEMPTED) in closed
// loop with the point robot.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mlps_sim/env.h"
#include "mlps_skills/runtime/skill_runner.h"

namespace mlps_skills {
namespace {

const char* kLib = R"([
  {name: door, kind: scripted, controller: doorway, duration: 300, z_lower: [-1], z_upper: [1]},
  {name: go, kind: scripted, controller: waypoint, duration: 60, z_lower: [-1, -1], z_upper: [1, 1]},
  {name: push, kind: scripted, controller: box}
])";

std::unique_ptr<mlps_sim::Env> pointGoal(int horizon = 400) {
  YAML::Node fam(YAML::NodeType::Map);
  fam["horizon"] = horizon;
  return mlps_sim::makeEnv("point",
                           mlps_sim::ConfigReader(YAML::Node(YAML::NodeType::Map), "robot"), "goal",
                           mlps_sim::ConfigReader(fam, "family"));
}

bool contains(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

TEST(CheckGoal, RejectsBadGoalsSayingWhatWasExpected) {
  const SkillLibrary lib = SkillLibrary::fromString(kLib);
  const SkillRunnerConfig cfg;
  auto check = [&](GoalRequest g, const std::string& server = "") {
    return checkGoal(lib, g, cfg, server);
  };

  CheckedGoal g = check({"go", 0, {0.1}, 0});
  EXPECT_FALSE(g.ok);
  EXPECT_TRUE(contains(g.message, "expects z of length 2; got 1")) << g.message;

  g = check({"go", 0, {0.1, std::numeric_limits<double>::quiet_NaN()}, 0});
  EXPECT_FALSE(g.ok);
  EXPECT_TRUE(contains(g.message, "z[1]") && contains(g.message, "not finite")) << g.message;
  g = check({"go", 0, {std::numeric_limits<double>::infinity(), 0.0}, 0});
  EXPECT_FALSE(g.ok);

  g = check({"fly", 0, {}, 0});
  EXPECT_FALSE(g.ok);
  EXPECT_TRUE(contains(g.message, "'fly'") && contains(g.message, "door, go, push")) << g.message;

  g = check({"", 3, {}, 0});
  EXPECT_FALSE(g.ok);
  EXPECT_TRUE(contains(g.message, "k = 3") && contains(g.message, "0..2")) << g.message;
  g = check({"", -1, {}, 0});
  EXPECT_FALSE(g.ok);

  g = check({"door", 0, {0.1}, 0}, "go");  // sent to /skills/go but names another skill
  EXPECT_FALSE(g.ok);
  EXPECT_TRUE(contains(g.message, "/skills/door")) << g.message;

  g = check({"", 0, {0.1}, 200000});
  EXPECT_FALSE(g.ok);
  EXPECT_TRUE(contains(g.message, "max_steps 200000")) << g.message;
}

TEST(CheckGoal, ResolvesByNameKOrServerAndAppliesDefaults) {
  const SkillLibrary lib = SkillLibrary::fromString(kLib);
  const SkillRunnerConfig cfg;
  CheckedGoal g = checkGoal(lib, {"", 1, {0.2, -0.3}, 0}, cfg);
  ASSERT_TRUE(g.ok) << g.message;
  EXPECT_EQ(g.k, 1);
  EXPECT_EQ(g.max_steps, 60);  // the skill's duration
  EXPECT_FALSE(g.clipped);
  g = checkGoal(lib, {"", 7, {}, 5}, cfg, "push");  // the server decides, k is ignored
  ASSERT_TRUE(g.ok) << g.message;
  EXPECT_EQ(g.k, 2);
  EXPECT_EQ(g.max_steps, 5);
}

TEST(CheckGoal, ClipsOutOfBoundsZByDefaultOrRejectsWhenConfigured) {
  const SkillLibrary lib = SkillLibrary::fromString(kLib);
  SkillRunnerConfig cfg;
  CheckedGoal g = checkGoal(lib, {"go", 0, {1.5, -0.2}, 0}, cfg);
  ASSERT_TRUE(g.ok);
  EXPECT_TRUE(g.clipped);
  EXPECT_EQ(g.z, (std::vector<double>{1.0, -0.2}));
  EXPECT_TRUE(contains(g.message, "z[0] = 1.5 outside [-1, 1] clipped to 1")) << g.message;
  cfg.clip_z = false;
  g = checkGoal(lib, {"go", 0, {1.5, -0.2}, 0}, cfg);
  EXPECT_FALSE(g.ok);
  EXPECT_TRUE(contains(g.message, "clip_z is off")) << g.message;
}

TEST(SkillRun, DoorwaySkillSucceedsWhenZMatchesTheDoor) {
  auto env = pointGoal();
  env->reset({4.0}, 1);
  SkillLibrary lib = SkillLibrary::fromString(kLib);
  lib.bind(env->layout());
  const CheckedGoal g = checkGoal(lib, {"door", 0, {0.4}, 0}, SkillRunnerConfig{});
  const InProcessResult r = runInProcess(*env, lib.at(0), g);
  EXPECT_EQ(r.status.outcome, SkillOutcome::Succeeded) << r.status.message;
  EXPECT_GT(r.steps, 10);
  EXPECT_LT(r.steps, 300);
  EXPECT_GT(r.total_return, 0.0);
}

TEST(SkillRun, StepLimitGivesTimedOutAndEpisodeEndGivesFailedWithTheReason) {
  auto env = pointGoal(30);
  env->reset({4.0}, 1);  // the layout exists once the task is set
  SkillLibrary lib = SkillLibrary::fromString(kLib);
  lib.bind(env->layout());
  InProcessResult r = runInProcess(*env, lib.at(0), checkGoal(lib, {"door", 0, {0.4}, 12}, {}));
  EXPECT_EQ(r.status.outcome, SkillOutcome::TimedOut) << r.status.message;
  EXPECT_EQ(r.steps, 12);
  EXPECT_TRUE(contains(r.status.message, "step limit 12")) << r.status.message;
  // The same call continues the episode; it hits the family's horizon (30) first.
  r = runInProcess(*env, lib.at(0), checkGoal(lib, {"door", 0, {0.4}, 100}, {}));
  EXPECT_EQ(r.status.outcome, SkillOutcome::Failed) << r.status.message;
  EXPECT_EQ(r.steps, 18);
  EXPECT_TRUE(contains(r.status.message, "timeout")) << r.status.message;
  // A goal on the ended episode fails at once, telling the user to reset.
  r = runInProcess(*env, lib.at(0), checkGoal(lib, {"door", 0, {0.4}, 0}, {}));
  EXPECT_EQ(r.status.outcome, SkillOutcome::Failed);
  EXPECT_EQ(r.steps, 0);
  EXPECT_TRUE(contains(r.status.message, "reset")) << r.status.message;
}

TEST(SkillRun, WaypointEndsOnItsOwnCriterionAndNotesClipping) {
  auto env = pointGoal();
  env->reset({4.0}, 1);
  SkillLibrary lib = SkillLibrary::fromString(kLib);
  lib.bind(env->layout());
  const CheckedGoal g = checkGoal(lib, {"go", 0, {0.3, 1.7}, 0}, {});
  ASSERT_TRUE(g.clipped);
  const InProcessResult r = runInProcess(*env, lib.at(1), g);
  EXPECT_EQ(r.status.outcome, SkillOutcome::Succeeded) << r.status.message;
  EXPECT_TRUE(contains(r.status.message, "clipped")) << r.status.message;
}

TEST(SkillRun, PreemptFeedbackAndAbortBookkeeping) {
  auto env = pointGoal();
  env->reset({4.0}, 1);
  SkillLibrary lib = SkillLibrary::fromString(kLib);
  lib.bind(env->layout());
  SkillRun run(lib.at(0), checkGoal(lib, {"door", 0, {0.4}, 0}, {}), 4);
  ASSERT_FALSE(run.start(env->observation(), false).finished);
  int feedback = 0;
  ObservedStep s;
  for (int i = 0; i < 10; ++i) {
    const auto r = env->step(run.action());
    s.obs = env->observation();
    s.reward = r.reward;
    ASSERT_FALSE(run.observe(s).finished);
    feedback += run.feedbackDue() ? 1 : 0;
  }
  EXPECT_EQ(feedback, 2);  // steps 4 and 8
  RunStatus st = run.preempt("canceled by the client");
  EXPECT_EQ(st.outcome, SkillOutcome::Preempted);
  EXPECT_TRUE(contains(st.message, "after 10 steps")) << st.message;
  EXPECT_EQ(run.abort("late").outcome, SkillOutcome::Preempted);  // the first outcome stays
  EXPECT_THROW(SkillRun(lib.at(0), checkGoal(lib, {"door", 0, {}, 0}, {}), 1),
               std::invalid_argument);
}

// What a server sees over ROS (Observation.subtask_done): a course barrier passed mid-episode
// ends the call SUCCEEDED, while the episode goes on.
TEST(SkillRun, SubtaskDoneEndsTheCallSucceededBeforeTheEpisodeEnds) {
  auto env = pointGoal();
  env->reset({4.0}, 1);
  SkillLibrary lib = SkillLibrary::fromString(kLib);
  lib.bind(env->layout());
  SkillRun run(lib.at(0), checkGoal(lib, {"door", 0, {0.4}, 0}, {}), 100);
  ASSERT_FALSE(run.start(env->observation(), false).finished);
  ObservedStep s;
  s.obs = env->observation();
  ASSERT_FALSE(run.observe(s).finished);
  s.subtask_done = true;
  const RunStatus st = run.observe(s);
  EXPECT_TRUE(st.finished);
  EXPECT_EQ(st.outcome, SkillOutcome::Succeeded) << st.message;
  EXPECT_TRUE(contains(st.message, "subtask done")) << st.message;
}

TEST(SkillRunnerConfig, ReadsAndValidates) {
  const auto c = readSkillRunnerConfig(mlps_sim::ConfigReader::fromString(
      "{feedback_every: 3, clip_z: false, mode: realtime, sim_wait: 0.5}"));
  EXPECT_EQ(c.feedback_every, 3);
  EXPECT_FALSE(c.clip_z);
  EXPECT_EQ(c.mode, "realtime");
  try {
    readSkillRunnerConfig(mlps_sim::ConfigReader::fromString("{mode: fast}", "server"));
    FAIL();
  } catch (const mlps_sim::ConfigError& e) {
    EXPECT_TRUE(contains(e.what(), "mode") && contains(e.what(), "lockstep")) << e.what();
  }
  EXPECT_THROW(readSkillRunnerConfig(mlps_sim::ConfigReader::fromString("{feedback_every: 0}")),
               mlps_sim::ConfigError);
}

}  // namespace
}  // namespace mlps_skills
