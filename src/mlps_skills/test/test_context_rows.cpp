// Context rows are what the encoder sees; a trained encoder meets exactly these columns again in
// mlps_eval and the skill servers, so their order is part of the artifact format.
#include <gtest/gtest.h>

#include "mlps_skills/learning/meta_test.h"

namespace mlps_skills {
namespace {

mlps_sim::ObsLayout pointLayout() {
  mlps_sim::ObsLayout l;
  l.add("x", 1);
  l.add("y", 1);
  l.add("vel", 2);
  return l;
}

TransitionBatch oneTransition() {
  TransitionBatch b;
  b.resize(1, 4, 2);
  b.obs = {1.0f, 2.0f, 0.5f, 0.5f};
  b.action = {0.3f, -0.4f};
  b.reward = {0.25f};
  b.next_obs = {1.5f, 1.0f, 0.0f, 0.0f};
  return b;
}

std::vector<float> rows(const ContextSpec& s, const TransitionBatch& b) {
  std::vector<float> out(static_cast<size_t>(s.dim()) * b.rows);
  contextRows(s, b, out.data());
  return out;
}

TEST(ContextRows, StateActionRewardByDefault) {
  MlpsConfig m;
  const ContextSpec s = makeContextSpec(m, pointLayout(), {"x", "y"}, 2);
  EXPECT_EQ(s.dim(), 5);
  EXPECT_EQ(rows(s, oneTransition()), (std::vector<float>{1.0f, 2.0f, 0.3f, -0.4f, 0.25f}));
}

TEST(ContextRows, NextStateThenDisplacementAfterTheReward) {
  MlpsConfig m;
  m.context_next_obs = true;
  m.context_obs_delta = true;
  const ContextSpec s = makeContextSpec(m, pointLayout(), {"x", "y"}, 2);
  ASSERT_EQ(s.dim(), 9);
  EXPECT_EQ(rows(s, oneTransition()),
            (std::vector<float>{1.0f, 2.0f, 0.3f, -0.4f, 0.25f, 1.5f, 1.0f, 0.5f, -1.0f}));
}

TEST(ContextRows, StepColumnsAreTheRewardThenTheDisplacement) {
  MlpsConfig m;
  m.context_next_obs = true;
  EXPECT_EQ(makeContextSpec(m, pointLayout(), {"x", "y"}, 2).stepColumns(), std::vector<int>{4});
  m.context_obs_delta = true;
  EXPECT_EQ(makeContextSpec(m, pointLayout(), {"x", "y"}, 2).stepColumns(),
            (std::vector<int>{4, 7, 8}));
}

TEST(ContextRows, DisplacementAloneAndTheEncoderInputMatches) {
  MlpsConfig m;
  m.context_obs_delta = true;
  m.encoder_hidden = {8};
  const ContextSpec s = makeContextSpec(m, pointLayout(), {"y"}, 2);
  EXPECT_EQ(rows(s, oneTransition()), (std::vector<float>{2.0f, 0.3f, -0.4f, 0.25f, -1.0f}));
  const EncoderSpec es = makeEncoderSpec(m, s, 3);
  EXPECT_EQ(es.in_dim, s.dim());
  EXPECT_EQ(es.z_dim, 3);
  EXPECT_EQ(es.hidden, std::vector<int>{8});
}

}  // namespace
}  // namespace mlps_skills
