#include <gtest/gtest.h>

#include "mlps_sim/env.h"
#include "test_helpers.h"

namespace mlps_sim {
namespace {

TEST(GoalFamily, ThroughTheDoorEarnsDoorThenGoalBonus) {
  auto env = test::makeEnv("point", "goal");
  env->reset({6.0}, 1);
  const auto& layout = env->layout();
  double total = 0;
  bool door_bonus = false, goal_bonus = false;
  StepResult r;
  for (int t = 0; t < env->horizon(); ++t) {
    auto obs = env->observation();
    double x = obs[layout.entry("x").start];
    double y = obs[layout.entry("y").start];  // relative to the midlane (wall)
    Eigen::Vector2d target = y < 0.5 ? Eigen::Vector2d(6.0, 1.0) : Eigen::Vector2d(0.0, 15.0);
    auto a = test::towards({x, y}, target);
    r = env->step(a);
    total += r.reward;
    if (r.reward > 5 && r.reward < 15) door_bonus = true;
    if (r.reward > 15) goal_bonus = true;
    if (r.done) break;
  }
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_EQ(r.reason, "success");
  EXPECT_TRUE(door_bonus);
  EXPECT_TRUE(goal_bonus);
  // Progress terms telescope: total = (start-to-door + door-to-goal distances) + 10 + 20, less
  // what was lost by the detour below the wall.
  EXPECT_GT(total, 30.0 + 20.0);
  EXPECT_LT(total, 30.0 + 33.0);
}

TEST(GoalFamily, WallBlocksAStraightPath) {
  auto env = test::makeEnv("point", "goal");
  env->reset({-8.0}, 2);
  StepResult r;
  double max_y = -1e9;
  for (int t = 0; t < 150 && !r.done; ++t) {
    r = env->step({0.0, 1.0});
    max_y = std::max(max_y, env->observation()[env->layout().entry("y").start]);
  }
  EXPECT_FALSE(r.success);
  EXPECT_LT(max_y, 0.0) << "the robot went through the wall";
}

TEST(GoalFamily, RejectsOutOfRangeDoor) {
  auto env = test::makeEnv("point", "goal");
  try {
    env->reset({11.0}, 1);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("door_x"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[-10, 10]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mlps_sim
