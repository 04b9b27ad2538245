#include <gtest/gtest.h>

#include "test_helpers.h"

namespace mlps_hps {
namespace {

mlps_skills::SkillInfo info(std::vector<double> lo, std::vector<double> hi) {
  mlps_skills::SkillInfo i;
  i.name = "s";
  i.z_dim = static_cast<int>(lo.size());
  i.z_lower = lo;
  i.z_upper = hi;
  return i;
}

TEST(ZMapping, UnitCubeMapsAffinelyOntoTheSkillBounds) {
  auto i = info({-2.0, 0.5}, {4.0, 1.5});
  EXPECT_EQ(mapZ(i, {-1.0, -1.0}), (std::vector<double>{-2.0, 0.5}));
  EXPECT_EQ(mapZ(i, {1.0, 1.0}), (std::vector<double>{4.0, 1.5}));
  auto mid = mapZ(i, {0.0, 0.5});
  EXPECT_DOUBLE_EQ(mid[0], 1.0);
  EXPECT_DOUBLE_EQ(mid[1], 1.25);
  // Outside the unit cube: clipped to the bounds, never beyond.
  auto out = mapZ(i, {3.0, -7.0});
  EXPECT_DOUBLE_EQ(out[0], 4.0);
  EXPECT_DOUBLE_EQ(out[1], 0.5);
  auto back = unmapZ(i, mapZ(i, {0.3, -0.6}));
  EXPECT_NEAR(back[0], 0.3, 1e-12);
  EXPECT_NEAR(back[1], -0.6, 1e-12);
}

class TwoDoors : public ::testing::Test {
 protected:
  void SetUp() override {
    e = test::experiment();
    tp = makeTpamdp(e);
    task = experimentTask(e, tp->env().family());
  }
  Experiment e;
  std::unique_ptr<Tpamdp> tp;
  mlps_sim::TaskParams task;
};

TEST_F(TwoDoors, RightDoorwayCallsEndAtEachBarrierAndSumTheSparseReward) {
  auto s = tp->reset(task, 1);
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(tp->stateDim(), 3);
  HighLevelStep h1 = tp->step(0, {0.6});  // door 0 at x = 6
  ASSERT_EQ(h1.z.size(), 1u);
  EXPECT_NEAR(h1.z[0], 0.6, 1e-12);  // bounds [-1, 1]: identity
  EXPECT_FALSE(h1.done);
  EXPECT_DOUBLE_EQ(h1.reward, 5.0);  // one barrier, summed over the call
  EXPECT_LT(h1.low_steps, 120);      // ended early on subtask_done, not by T
  EXPECT_EQ(h1.subtasks_completed, 1);
  EXPECT_DOUBLE_EQ(h1.state[2], 1.0);   // barriers passed
  EXPECT_NEAR(h1.state[1], 25.0, 1.5);  // at the first barrier's goal
  HighLevelStep h2 = tp->step(0, {-0.4});
  EXPECT_TRUE(h2.done);
  EXPECT_FALSE(h2.truncated);
  EXPECT_TRUE(h2.terminal);
  EXPECT_TRUE(h2.success);
  EXPECT_DOUBLE_EQ(h2.reward, 5.0 + 100.0);
  EXPECT_EQ(tp->decisions(), 2);
  EXPECT_THROW(tp->step(0, {0.0}), std::logic_error);
}

TEST_F(TwoDoors, AWrongDoorRunsTheFullDurationWithoutReward) {
  tp->reset(task, 2);
  HighLevelStep h = tp->step(0, {-0.5});  // door is at +6, skill aims at -5
  EXPECT_EQ(h.low_steps, 120);
  EXPECT_DOUBLE_EQ(h.reward, 0.0);
  EXPECT_FALSE(h.done);
  EXPECT_FALSE(h.terminal);
  EXPECT_LT(h.state[1], 10.0);  // still below the first wall (y_course of the wall is 10)
}

TEST_F(TwoDoors, HighLevelHorizonTruncates) {
  tp->reset(task, 3);
  HighLevelStep h;
  for (int i = 0; i < 4; ++i) {
    ASSERT_FALSE(tp->done());
    h = tp->step(1, {0.0, 0.0});  // waypoint to where it already is: ends at once
    EXPECT_LE(h.low_steps, 60);
  }
  EXPECT_TRUE(h.done);
  EXPECT_TRUE(h.truncated);
  EXPECT_EQ(h.reason, "decisions");
  // The task is "solve it in max_decisions calls": nothing follows the last call, so the critic
  // must not bootstrap from it (the trainer stores h.terminal).
  EXPECT_TRUE(h.terminal);
}

// make_coffee's horizon is 5 x 500 steps: five failed calls reach it on the fifth decision. The
// decisions horizon is what ends such an episode, so it must stay terminal, not turn into the
// env's cut (which the critic bootstraps through, valuing five wasted calls like a fresh start).
TEST_F(TwoDoors, TheDecisionsHorizonStaysTerminalWhenTheEnvTimesOutOnTheSameCall) {
  e.family_config["horizon"] = 4 * 120;  // four wrong-door calls of 120 steps each
  tp = makeTpamdp(e);
  tp->reset(task, 2);
  HighLevelStep h;
  for (int i = 0; i < 4; ++i) h = tp->step(0, {-0.5});
  EXPECT_EQ(tp->env().episodeStep(), 480);
  EXPECT_TRUE(h.done);
  EXPECT_TRUE(h.truncated);
  EXPECT_EQ(h.reason, "decisions");
  EXPECT_TRUE(h.terminal);
}

// An env that times out before the decisions horizon is a cut, as before.
TEST_F(TwoDoors, AnEnvTimeoutBeforeTheLastDecisionIsACut) {
  e.family_config["horizon"] = 2 * 120;
  tp = makeTpamdp(e);
  tp->reset(task, 2);
  tp->step(0, {-0.5});
  HighLevelStep h = tp->step(0, {-0.5});
  EXPECT_TRUE(h.done);
  EXPECT_TRUE(h.truncated);
  EXPECT_FALSE(h.terminal);
  EXPECT_EQ(h.reason, "timeout");
}

TEST_F(TwoDoors, HighLevelHorizonIsACutWhenConfigured) {
  e.tpamdp.decisions_terminal = false;
  tp = makeTpamdp(e);
  tp->reset(task, 3);
  HighLevelStep h;
  for (int i = 0; i < 4; ++i) {
    h = tp->step(1, {0.0, 0.0});
    EXPECT_FALSE(h.terminal);
  }
  EXPECT_TRUE(h.done);
  EXPECT_TRUE(h.truncated);
}

TEST_F(TwoDoors, DecisionsStateEntryCountsTheCallsMade) {
  e.tpamdp.state = {"x", "decisions", "barriers"};
  tp = makeTpamdp(e);
  EXPECT_EQ(tp->stateDim(), 3);
  auto s = tp->reset(task, 3);
  EXPECT_DOUBLE_EQ(s[1], 0.0);
  HighLevelStep h = tp->step(1, {0.0, 0.0});
  EXPECT_DOUBLE_EQ(h.state[1], 1.0);
  h = tp->step(0, {0.6});
  EXPECT_DOUBLE_EQ(h.state[1], 2.0);
  EXPECT_DOUBLE_EQ(h.state[2], 1.0);  // the observation entries are unchanged around it
  EXPECT_DOUBLE_EQ(tp->reset(task, 4)[1], 0.0);
}

TEST(TpamdpConfig, ReadsDecisionsTerminal) {
  YAML::Node n = YAML::Load("{state: [x], max_decisions: 3, decisions_terminal: false}");
  TpamdpConfig c = readTpamdpConfig(mlps_sim::ConfigReader(n, "tpamdp"));
  EXPECT_EQ(c.max_decisions, 3);
  EXPECT_FALSE(c.decisions_terminal);
  EXPECT_TRUE(TpamdpConfig().decisions_terminal);
}

TEST_F(TwoDoors, SkillEndsOnItsOwnFinishCondition) {
  tp->reset(task, 4);
  HighLevelStep h = tp->step(1, {0.3, 0.2});  // waypoint 3 m right, 2 m up
  EXPECT_LT(h.low_steps, 60);
  EXPECT_NEAR(h.state[0], 3.0, 0.6);
}

TEST_F(TwoDoors, BadActionsAreRefusedNamingTheProblem) {
  tp->reset(task, 5);
  try {
    tp->step(2, {0.0});
    FAIL();
  } catch (const std::out_of_range& ex) {
    EXPECT_NE(std::string(ex.what()).find("k = 2"), std::string::npos) << ex.what();
  }
  try {
    tp->step(1, {0.0});
    FAIL();
  } catch (const std::invalid_argument& ex) {
    EXPECT_NE(std::string(ex.what()).find("length 2"), std::string::npos) << ex.what();
  }
  EXPECT_THROW(tp->step(0, {std::nan("")}), std::invalid_argument);
}

}  // namespace
}  // namespace mlps_hps
