// SkillCallStats: what skill_server's /diagnostics status of one skill says (counts per outcome,
// last outcome, duration and steps) and the level an rqt user sees (OK / WARN / ERROR).
#include <gtest/gtest.h>

#include <map>

#include "mlps_skills/runtime/call_stats.h"

namespace mlps_skills {
namespace {

std::map<std::string, std::string> values(const CallStatus& s) {
  return std::map<std::string, std::string>(s.values.begin(), s.values.end());
}

TEST(SkillCallStats, BeforeAnyCallItIsOkWithZeroCounts) {
  const SkillCallStats stats;
  const CallStatus s = stats.status(true);
  EXPECT_EQ(s.level, HealthLevel::Ok);
  EXPECT_EQ(s.message, "no calls yet");
  auto v = values(s);
  EXPECT_EQ(v["calls"], "0");
  EXPECT_EQ(v["last outcome"], "none");
  EXPECT_EQ(v["sim connected"], "true");
}

TEST(SkillCallStats, CountsEveryOutcomeAndKeepsTheLastCall) {
  SkillCallStats stats;
  stats.record(SkillOutcome::Succeeded, 0.25, 120, "subtask done");
  stats.record(SkillOutcome::Succeeded, 0.5, 130, "subtask done");
  stats.record(SkillOutcome::TimedOut, 1.0, 300, "300 steps");
  stats.record(SkillOutcome::Failed, 0.1, 40, "episode ended: fell");
  stats.record(SkillOutcome::Preempted, 0.2, 50, "canceled by the client");
  stats.record(SkillOutcome::Aborted, 5.0, 0, "no sim_node at /sim");
  stats.record(SkillOutcome::Rejected, 0.0, 0, "skill 'door' expects z of length 1; got 3");
  EXPECT_EQ(stats.calls(), 7u);
  EXPECT_EQ(stats.count(SkillOutcome::Succeeded), 2u);
  EXPECT_EQ(stats.last(), SkillOutcome::Rejected);
  auto v = values(stats.status(true));
  EXPECT_EQ(v["calls"], "7");
  EXPECT_EQ(v["succeeded"], "2");
  EXPECT_EQ(v["timed out"], "1");
  EXPECT_EQ(v["failed"], "1");
  EXPECT_EQ(v["preempted"], "1");
  EXPECT_EQ(v["aborted"], "1");
  EXPECT_EQ(v["rejected"], "1");
  EXPECT_EQ(v["last outcome"], "REJECTED");
  EXPECT_EQ(v["last message"], "skill 'door' expects z of length 1; got 3");
  EXPECT_EQ(v["last duration (s)"], "0.000");
  EXPECT_EQ(v["last steps"], "0");
  EXPECT_EQ(stats.status(true).message, "last call REJECTED after 0.000 s (7 calls)");
}

TEST(SkillCallStats, LevelFollowsTheLastOutcome) {
  const std::map<SkillOutcome, HealthLevel> rule = {
      {SkillOutcome::Succeeded, HealthLevel::Ok},  {SkillOutcome::TimedOut, HealthLevel::Ok},
      {SkillOutcome::Preempted, HealthLevel::Ok},  {SkillOutcome::Failed, HealthLevel::Warn},
      {SkillOutcome::Rejected, HealthLevel::Warn}, {SkillOutcome::Aborted, HealthLevel::Error}};
  for (const auto& [outcome, level] : rule) {
    SkillCallStats stats;
    stats.record(SkillOutcome::Aborted, 1.0, 0, "earlier");  // only the last call counts
    stats.record(outcome, 1.0, 10, "");
    EXPECT_EQ(stats.level(true), level) << toString(outcome);
    EXPECT_EQ(stats.status(true).level, level) << toString(outcome);
  }
}

TEST(SkillCallStats, NoSimNodeIsAnErrorWhateverTheLastCall) {
  SkillCallStats stats;
  EXPECT_EQ(stats.level(false), HealthLevel::Error);
  stats.record(SkillOutcome::Succeeded, 0.3, 100, "");
  const CallStatus s = stats.status(false);
  EXPECT_EQ(s.level, HealthLevel::Error);
  EXPECT_EQ(s.message.rfind("no sim_node connected", 0), 0u) << s.message;
  EXPECT_EQ(values(s)["sim connected"], "false");
}

TEST(SkillCallStats, AnOutOfRangeOutcomeCountsAsUnknown) {
  SkillCallStats stats;
  stats.record(static_cast<SkillOutcome>(42), 0.0, 0, "");
  EXPECT_EQ(stats.calls(), 1u);
  EXPECT_EQ(stats.count(SkillOutcome::Unknown), 1u);
  EXPECT_EQ(values(stats.status(true))["last outcome"], "UNKNOWN");
}

}  // namespace
}  // namespace mlps_skills
