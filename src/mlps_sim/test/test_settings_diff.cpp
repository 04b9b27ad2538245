// The key-by-key comparison behind the resume checks of mlps_train and hps_train.
#include <gtest/gtest.h>

#include "mlps_sim/settings_diff.h"

namespace mlps_sim {
namespace {

TEST(SettingsDiff, KeyOrderAndFormattingDoNotCount) {
  const auto a = flattenSettings(YAML::Load("train: {steps: 10, lr: 0.001}\nseed: 1"));
  const auto b = flattenSettings(YAML::Load("seed: 1\ntrain:\n  lr: 0.001\n  steps: 10\n"));
  EXPECT_EQ(settingsDifference(a, b), "");
}

TEST(SettingsDiff, NamesEachChangedAddedAndRemovedKeyWithBothValues) {
  const auto a = flattenSettings(YAML::Load("agent: {gamma: 0.99, hidden: [64, 64]}\nseed: 0"));
  const auto b = flattenSettings(YAML::Load("agent: {gamma: 0.9, hidden: [64, 64], tau: 0.01}"));
  EXPECT_EQ(settingsDifference(a, b),
            "agent.gamma: 0.99 -> 0.9; agent.tau: (unset) -> 0.01; seed: 0 -> (unset)");
}

TEST(SettingsDiff, ElementsOfAListOfMapsAreComparedOneByOne) {
  const auto a = flattenSettings(YAML::Load("skills: [{name: goal, duration: 200}, {name: box}]"));
  const auto b = flattenSettings(YAML::Load("skills: [{name: goal, duration: 300}, {name: box}]"));
  EXPECT_EQ(settingsDifference(a, b), "skills.0.duration: 200 -> 300");
}

TEST(SettingsDiff, ErasingAKeyDropsItsSubtreeButNotKeysThatOnlyShareItsPrefix) {
  auto s = flattenSettings(YAML::Load("train: {steps: 5, steps_prior: 3, eval: {every: 2}}"));
  eraseSettings(s, {"train.steps", "train.eval"});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s.begin()->first, "train.steps_prior");
}

}  // namespace
}  // namespace mlps_sim
