// SolveStats: hps_node's /diagnostics status (solves by outcome, the last solve, the level).
#include <gtest/gtest.h>

#include <map>

#include "mlps_hps/solve_stats.h"

namespace mlps_hps {
namespace {

std::map<std::string, std::string> values(const mlps_skills::CallStatus& s) {
  return std::map<std::string, std::string>(s.values.begin(), s.values.end());
}

TEST(SolveStats, CountsSolvesByOutcomeAndKeepsTheLast) {
  SolveStats st;
  EXPECT_EQ(st.status().message, "no solves yet");
  EXPECT_EQ(st.level(), mlps_skills::HealthLevel::Ok);
  st.record(true, "success", 125.0, 5, 9.0);
  st.record(false, "max_decisions", 40.0, 10, 12.0);
  st.record(false, "preempted", 3.0, 1, 0.5);
  auto v = values(st.status());
  EXPECT_EQ(v["solves"], "3");
  EXPECT_EQ(v["solved"], "1");
  EXPECT_EQ(v["not solved"], "2");
  EXPECT_EQ(v["preempted"], "1");
  EXPECT_EQ(v["errors"], "0");
  EXPECT_EQ(v["last outcome"], "not solved");
  EXPECT_EQ(v["last reason"], "preempted");
  EXPECT_EQ(v["last decisions"], "1");
  EXPECT_EQ(st.level(), mlps_skills::HealthLevel::Ok);
}

TEST(SolveStats, AnErrorIsAnErrorUntilTheNextSolveEndsOtherwise) {
  SolveStats st;
  st.record(false, "error", 0.0, 0, 0.1);
  EXPECT_EQ(st.level(), mlps_skills::HealthLevel::Error);
  EXPECT_EQ(st.status().level, mlps_skills::HealthLevel::Error);
  EXPECT_EQ(values(st.status())["errors"], "1");
  st.record(true, "success", 10.0, 2, 1.0);
  EXPECT_EQ(st.level(), mlps_skills::HealthLevel::Ok);
  EXPECT_EQ(values(st.status())["last outcome"], "solved");
}

}  // namespace
}  // namespace mlps_hps
