// hps_node's message conversions (no roscore): the served skill list, goals, results,
// decisions, transitions and markers; and the refusal of an artifact that does not match what
// a skill server lists.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "hps_conversions.h"
#include "mlps_hps/experiment.h"

namespace mlps_hps {
namespace {

const std::string kFixture = std::string(MLPS_HPS_FIXTURES) + "/point_course_2b_small";

mlps_msgs::SkillInfo info(const std::string& name, std::uint32_t k, const std::string& kind,
                          std::uint32_t dz, std::uint32_t duration) {
  mlps_msgs::SkillInfo m;
  m.name = name;
  m.k = k;
  m.kind = kind;
  m.z_dim = dz;
  m.z_lower.assign(dz, -1.0);
  m.z_upper.assign(dz, 1.0);
  m.duration = duration;
  return m;
}

// What skill_server lists for config/hps/solve/point_course_2b_skills.yaml.
std::vector<mlps_msgs::SkillInfo> servedList() {
  return {info("doorway", 0, "parameterized", 1, 150), info("bridge", 1, "parameterized", 1, 150),
          info("gather", 2, "parameterized", 2, 200), info("box", 3, "discrete", 0, 250)};
}

mlps_sim::ObsLayout courseLayout() {
  mlps_sim::ObsLayout l;
  l.add("x", 1);
  l.add("y", 1);
  l.add("proprio", 4);
  l.add("y_course", 1);
  l.add("barriers", 1);
  return l;
}

TEST(HpsConversions, SkillListBecomesCoreInfosInKOrder) {
  auto skills = ros_conv::skillsFromList(servedList());
  ASSERT_EQ(skills.size(), 4u);
  EXPECT_EQ(skills[2].name, "gather");
  EXPECT_EQ(skills[2].z_dim, 2);
  EXPECT_EQ(skills[2].z_upper, (std::vector<double>{1.0, 1.0}));
  EXPECT_EQ(skills[3].kind, mlps_skills::SkillKind::Discrete);
  EXPECT_EQ(skills[1].duration, 150);

  auto shuffled = servedList();
  std::swap(shuffled[0], shuffled[1]);
  EXPECT_THROW(ros_conv::skillsFromList(shuffled), std::invalid_argument);
  auto bad_kind = servedList();
  bad_kind[0].kind = "continuous";
  EXPECT_THROW(ros_conv::skillsFromList(bad_kind), std::invalid_argument);
}

TEST(HpsConversions, ArtifactIsRefusedWhenTheServerListsOtherSkills) {
  torch::set_num_threads(1);
  EXPECT_NO_THROW(
      { HighLevelPolicy p(kFixture, {}, ros_conv::skillsFromList(servedList()), courseLayout()); });
  auto other = servedList();
  other[1] = info("wind", 1, "parameterized", 1, 150);
  try {
    HighLevelPolicy p(kFixture, {}, ros_conv::skillsFromList(other), courseLayout());
    FAIL() << "a skill list with 'wind' for 'bridge' was accepted";
  } catch (const ArtifactError& e) {
    EXPECT_NE(std::string(e.what()).find("name 'bridge' in the artifact, 'wind' configured"),
              std::string::npos)
        << e.what();
  }
  auto dims = servedList();
  dims[2] = info("gather", 2, "parameterized", 3, 200);
  try {
    HighLevelPolicy p(kFixture, {}, ros_conv::skillsFromList(dims), courseLayout());
    FAIL() << "a gather skill with z_dim 3 was accepted";
  } catch (const ArtifactError& e) {
    EXPECT_NE(std::string(e.what()).find("'gather' z_dim 2 in the artifact, 3 configured"),
              std::string::npos)
        << e.what();
  }
}

TEST(HpsConversions, GoalCarriesTheMappedZByName) {
  PlannedCall c;
  c.k = 1;
  c.skill = "bridge";
  c.z_unit = {0.5};
  c.z = {1.5};
  auto g = ros_conv::goalFromCall(c);
  EXPECT_EQ(g.skill, "bridge");
  EXPECT_EQ(g.k, 1);
  EXPECT_EQ(g.z, std::vector<double>{1.5});
  EXPECT_EQ(g.max_steps, 0u);
}

TEST(HpsConversions, ResultKeepsTheFinalObservationOnlyIfItFitsTheLayout) {
  mlps_msgs::ExecuteSkillResult r;
  r.outcome = mlps_msgs::ExecuteSkillResult::FAILED;
  r.message = "episode ended (fell)";
  r.steps = 42;
  r.total_return = 5.0;
  r.final_observation.data = {1, 2, 3, 4, 5, 6, 7, 8};
  r.final_observation.done = true;
  r.final_observation.reason = "fell";
  CallResult c = ros_conv::callResultFromMsg(r, 8);
  EXPECT_EQ(c.outcome, mlps_msgs::ExecuteSkillResult::FAILED);
  EXPECT_STREQ(outcomeName(c.outcome), "FAILED");
  // A result nobody filled in is not a success (issue 31): outcome 0 is UNKNOWN.
  EXPECT_STREQ(outcomeName(ros_conv::callResultFromMsg(mlps_msgs::ExecuteSkillResult(), 8).outcome),
               "UNKNOWN");
  EXPECT_STREQ(outcomeName(mlps_msgs::ExecuteSkillResult::SUCCEEDED), "SUCCEEDED");
  EXPECT_STREQ(outcomeName(mlps_msgs::ExecuteSkillResult::ABORTED), "ABORTED");
  EXPECT_STREQ(outcomeName(42), "UNKNOWN");
  EXPECT_EQ(c.low_steps, 42);
  EXPECT_DOUBLE_EQ(c.reward, 5.0);
  EXPECT_TRUE(c.have_obs);
  EXPECT_TRUE(c.done);
  EXPECT_EQ(c.reason, "fell");
  // An ABORTED call before any observation (no sim_node) has an empty one.
  r.final_observation = mlps_msgs::Observation();
  c = ros_conv::callResultFromMsg(r, 8);
  EXPECT_FALSE(c.have_obs);
  EXPECT_FALSE(c.done);
}

TEST(HpsConversions, DecisionAndTransitionMessagesCarryEveryField) {
  PlannedCall c;
  c.k = 0;
  c.skill = "doorway";
  c.z_unit = {0.25};
  c.z = {0.25};
  c.stored = {0.25};
  c.q = 80.5;
  CallResult res;
  res.outcome = mlps_msgs::ExecuteSkillResult::PREEMPTED;
  res.subtask_done = true;
  res.reward = 5.0;
  res.low_steps = 61;
  HighLevelTransition t;
  t.state = {0.1, 0.2, 0.0};
  t.k = 0;
  t.stored = {0.25};
  t.reward = 5.0;
  t.next_state = {2.5, 17.0, 1.0};
  const auto d = ros_conv::toDecisionMsg(c, t.state, res, t, 3, 0, ros::Time(12.5));
  EXPECT_EQ(d.skill, "doorway");
  EXPECT_EQ(d.outcome_name, "PREEMPTED");
  EXPECT_TRUE(d.subtask_done);
  EXPECT_DOUBLE_EQ(d.q, 80.5);
  EXPECT_EQ(d.low_level_steps, 61u);
  EXPECT_EQ(d.episode, 3u);
  CallResult none;
  EXPECT_EQ(ros_conv::toDecisionMsg(c, t.state, none, t, 3, 1, ros::Time(1)).outcome,
            mlps_msgs::HpsDecision::NO_RESULT);

  const auto m = ros_conv::toTransitionMsg(t, "hps", 3, 0, ros::Time(12.5));
  EXPECT_EQ(m.algorithm, "hps");
  const HighLevelTransition back = ros_conv::transitionFromMsg(m);
  EXPECT_EQ(back.state, t.state);
  EXPECT_EQ(back.next_state, t.next_state);
  EXPECT_EQ(back.stored, t.stored);
  EXPECT_EQ(back.k, t.k);
  EXPECT_DOUBLE_EQ(back.reward, 5.0);
  EXPECT_EQ(back.terminal, t.terminal);
}

TEST(HpsConversions, MarkersSitWhereTheDecisionWasTakenOnePerStep) {
  PlannedCall c;
  c.k = 1;
  c.skill = "bridge";
  c.z = {-0.5};
  c.q = 100.0;
  const auto l = courseLayout();
  std::vector<double> obs(l.size(), 0.0);
  obs[l.entry("x").start] = 1.5;
  obs[l.entry("y_course").start] = 24.0;
  auto a = ros_conv::decisionMarkers(c, obs, l, 1, "world", ros::Time(3));
  ASSERT_EQ(a.markers.size(), 2u);
  EXPECT_DOUBLE_EQ(a.markers[0].pose.position.x, 1.5);
  EXPECT_DOUBLE_EQ(a.markers[0].pose.position.y, 24.0);
  EXPECT_EQ(a.markers[0].id, 1);
  EXPECT_EQ(a.markers[1].type, visualization_msgs::Marker::TEXT_VIEW_FACING);
  EXPECT_NE(a.markers[1].text.find("bridge"), std::string::npos);
  EXPECT_NE(a.markers[1].text.find("-0.50"), std::string::npos);
  EXPECT_EQ(a.markers[1].header.frame_id, "world");
}

TEST(HpsConversions, MarkersOfTheGripperSitAtItsHandScaledToTheTable) {
  PlannedCall c;
  c.skill = "button";
  c.z = {0.25, 0.5};
  mlps_sim::ObsLayout l;
  l.add("hand", 3);
  l.add("grip", 1);
  const std::vector<double> obs{0.1, 0.6, 0.2, 1.0};
  auto a = ros_conv::decisionMarkers(c, obs, l, 2, "world", ros::Time(3), 0.1);
  ASSERT_EQ(a.markers.size(), 2u);
  EXPECT_DOUBLE_EQ(a.markers[0].pose.position.x, 0.1);
  EXPECT_DOUBLE_EQ(a.markers[0].pose.position.y, 0.6);
  EXPECT_DOUBLE_EQ(a.markers[0].pose.position.z, 0.2);
  EXPECT_NEAR(a.markers[0].scale.x, 0.04, 1e-12);
  EXPECT_NEAR(a.markers[1].pose.position.z, 0.42, 1e-12);  // above the hand: 0.1 x (1 + 0.6 x 2)
  EXPECT_NEAR(a.markers[1].scale.z, 0.05, 1e-12);
  EXPECT_NE(a.markers[1].text.find("z=[0.25, 0.50]"), std::string::npos);
}

}  // namespace
}  // namespace mlps_hps
