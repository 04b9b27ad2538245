// skill_server's parameter tree and message conversions (no roscore).
#include <gtest/gtest.h>

#include "skill_conversions.h"

namespace mlps_skills {
namespace {

using mlps_sim::ConfigReader;

TEST(SkillServerConfig, ReadsSkillsOrADirectoryAndRejectsUnknownKeys) {
  auto c = ros_conv::readSkillServerConfig(
      ConfigReader::fromString("{sim: /robot1/sim, skills: [{name: go, kind: scripted, controller: "
                               "waypoint}], feedback_every: 3}"));
  EXPECT_EQ(c.sim, "/robot1/sim");
  EXPECT_EQ(c.runner.feedback_every, 3);
  EXPECT_EQ(ros_conv::makeLibrary(c).names(), std::vector<std::string>{"go"});
  c = ros_conv::readSkillServerConfig(
      ConfigReader::fromString("{skills: [{name: a}], skill_dir: /x}"));
  EXPECT_FALSE(c.skills);  // the directory replaces the list
  EXPECT_EQ(c.skill_dir, "/x");
  try {
    ros_conv::readSkillServerConfig(ConfigReader::fromString("{}"));
    FAIL();
  } catch (const mlps_sim::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("skill_dir"), std::string::npos) << e.what();
  }
  try {
    ros_conv::readSkillServerConfig(ConfigReader::fromString("{skill_dir: /x, feedback_evry: 3}"));
    FAIL();
  } catch (const mlps_sim::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("feedback_evry"), std::string::npos) << e.what();
  }
}

TEST(SkillConversions, OutcomesMatchTheActionConstants) {
  RunStatus st;
  st.finished = true;
  // Nothing filled in reads as UNKNOWN (0), never as success (issue 31).
  EXPECT_EQ(mlps_msgs::ExecuteSkillResult().outcome, mlps_msgs::ExecuteSkillResult::UNKNOWN);
  EXPECT_NE(mlps_msgs::ExecuteSkillResult().outcome, mlps_msgs::ExecuteSkillResult::SUCCEEDED);
  EXPECT_EQ(RunStatus().outcome, SkillOutcome::Unknown);
  EXPECT_STREQ(toString(SkillOutcome::Unknown), "UNKNOWN");
  const std::pair<SkillOutcome, int> pairs[] = {
      {SkillOutcome::Unknown, mlps_msgs::ExecuteSkillResult::UNKNOWN},
      {SkillOutcome::Succeeded, mlps_msgs::ExecuteSkillResult::SUCCEEDED},
      {SkillOutcome::TimedOut, mlps_msgs::ExecuteSkillResult::TIMED_OUT},
      {SkillOutcome::Failed, mlps_msgs::ExecuteSkillResult::FAILED},
      {SkillOutcome::Preempted, mlps_msgs::ExecuteSkillResult::PREEMPTED},
      {SkillOutcome::Rejected, mlps_msgs::ExecuteSkillResult::REJECTED},
      {SkillOutcome::Aborted, mlps_msgs::ExecuteSkillResult::ABORTED}};
  for (const auto& [o, v] : pairs) {
    st.outcome = o;
    st.message = toString(o);
    const auto r = ros_conv::toResultMsg(st, 7, 1.5, nullptr);
    EXPECT_EQ(r.outcome, v);
    EXPECT_EQ(r.steps, 7u);
    EXPECT_EQ(r.message, toString(o));
  }
  mlps_msgs::Observation o;
  o.data = {1, 2};
  o.done = true;
  o.reason = "fell";
  const ObservedStep s = ros_conv::observedStep(o);
  EXPECT_TRUE(s.done);
  EXPECT_EQ(s.reason, "fell");
  EXPECT_EQ(s.obs, (std::vector<double>{1, 2}));
  EXPECT_FALSE(s.subtask_done);
  o.subtask_done = true;  // a barrier passed: the skill call ends SUCCEEDED on it
  EXPECT_TRUE(ros_conv::observedStep(o).subtask_done);
  SkillInfo info;
  info.name = "go";
  info.z_dim = 1;
  info.z_lower = {-1};
  info.z_upper = {2};
  const auto m = ros_conv::toSkillInfoMsg(info, 3);
  EXPECT_EQ(m.k, 3u);
  EXPECT_EQ(m.kind, "parameterized");
  EXPECT_EQ(m.z_upper, std::vector<double>{2});
}

}  // namespace
}  // namespace mlps_skills
