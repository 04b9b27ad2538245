// Scripted controllers solve each coffee family and earn the MetaWorld-v2 reward terms that
// ENVIRONMENTS.md documents.
#include <gtest/gtest.h>

#include "coffee_test_helpers.h"
#include "mlps_sim/families/metaworld_reward.h"

namespace mlps_sim {
namespace {

using test::at;
using test::atMug;
using test::mugTo;
using test::Waypoint;

TEST(MetaworldReward, ToleranceAndHamacherMatchMetaworld) {
  EXPECT_DOUBLE_EQ(metaworld::tolerance(0.03, 0.0, 0.05, 0.2), 1.0);
  EXPECT_NEAR(metaworld::tolerance(0.25, 0.0, 0.05, 0.2), 0.1, 1e-12);  // one margin out
  EXPECT_NEAR(metaworld::tolerance(0.15, 0.0, 0.05, 0.2), 1.0 / (1.5 * 1.5 + 1.0), 1e-12);
  EXPECT_DOUBLE_EQ(metaworld::tolerance(0.06, 0.0, 0.05, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(metaworld::hamacher(0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(metaworld::hamacher(1.0, 0.3), 0.3);
  EXPECT_NEAR(metaworld::hamacher(0.5, 0.5), 0.25 / 0.75, 1e-12);
}

// Grasp from above and carry to the goal under the machine.
TEST(CoffeeScripted, PushCarriesTheMugUnderTheMachine) {
  auto env = test::coffeeEnv("coffee_push");
  const Eigen::Vector3d goal(0.04, 0.72, 0.035);
  env->reset({goal.x(), goal.y()}, 3);
  double first = -1, near_bonus = 0;
  bool grasp_paid = false;
  auto on = [&](const StepResult& r) {
    if (first < 0) first = r.reward;
    const Eigen::Vector3d hand = test::obsVec3(*env, "hand"), mug = test::obsVec3(*env, "mug");
    if ((hand - mug).norm() < 0.04 && r.reward > 1.0) near_bonus = std::max(near_bonus, r.reward);
    if (r.reward > 0.5 && (mug - goal).norm() > 0.1) grasp_paid = true;
  };
  auto r = test::runWaypoints(*env,
                              {
                                  Waypoint{atMug({0, 0, 0}), -1.0},
                                  Waypoint{atMug({0, 0, 0}), 1.0, 0.0, 10},
                                  Waypoint{mugTo(goal), 1.0, 0.003, 0, 0.3},
                                  Waypoint{mugTo(goal), 1.0, 0.0, 20, 0.3},
                              },
                              on);
  EXPECT_FALSE(r.done);  // the default end_on_success: false runs to the horizon
  EXPECT_TRUE(r.success);
  EXPECT_LT((test::obsVec3(*env, "mug") - goal).norm(), 0.025);
  EXPECT_DOUBLE_EQ(r.reward, 10.0);  // scaled distance < 0.05
  EXPECT_LT(first, 0.5);             // far from everything at the start
  EXPECT_GT(near_bonus, 1.0);        // + 1 + 5 in_place with the hand at the mug
  EXPECT_TRUE(grasp_paid);           // hamacher(caging, in_place) + bonus while carrying

  // With end_on_success the same run ends at the 0.07 threshold.
  auto ended = test::coffeeEnv("coffee_push", "{end_on_success: true}");
  ended->reset({goal.x(), goal.y()}, 3);
  auto e = test::runWaypoints(*ended, {
                                          Waypoint{atMug({0, 0, 0}), -1.0},
                                          Waypoint{atMug({0, 0, 0}), 1.0, 0.0, 10},
                                          Waypoint{mugTo(goal), 1.0, 0.003, 0, 0.3},
                                      });
  EXPECT_TRUE(e.done);
  EXPECT_TRUE(e.success);
  EXPECT_EQ(e.reason, "success");
  EXPECT_EQ(e.subtasks_completed, 1);
  EXPECT_NEAR((test::obsVec3(*ended, "mug") - goal).norm(), 0.07, 0.015);
}

// Hook the far finger behind the mug (gripper open) and drag it out from under the machine.
TEST(CoffeeScripted, PullHooksTheMugBackToTheGoal) {
  auto env = test::coffeeEnv("coffee_pull", "{end_on_success: false, mug_noise: 0.01}");
  const Eigen::Vector3d goal(0.0, 0.58, 0.035);
  env->reset({goal.x(), goal.y(), 0.0, 0.725}, 2);  // goal, spout
  const Eigen::Vector3d mug0 = test::obsVec3(*env, "mug");
  EXPECT_NEAR(mug0.y(), 0.725, 0.011);  // under the spout
  double near_bonus = 0;
  auto on = [&](const StepResult& r) {
    const Eigen::Vector3d hand = test::obsVec3(*env, "hand"), mug = test::obsVec3(*env, "mug");
    if ((hand - mug).norm() < 0.04) near_bonus = std::max(near_bonus, r.reward);
  };
  auto r = test::runWaypoints(*env,
                              {
                                  Waypoint{atMug({0, 0, 0}), -1.0},
                                  Waypoint{at({goal.x(), goal.y() - 0.02, 0.025}), -1.0, 0.002},
                                  Waypoint{at({goal.x(), goal.y() - 0.02, 0.025}), -1.0, 0.0, 20},
                              },
                              on);
  const Eigen::Vector3d mug = test::obsVec3(*env, "mug");
  EXPECT_TRUE(r.success) << "mug " << mug.transpose();
  EXPECT_LE((mug - goal).norm(), 0.07);
  EXPECT_GT(near_bonus, 1.0);  // the open hand at the mug earns 1 + 5 in_place
  EXPECT_GT(env->observation()[env->layout().entry("grip").start], 0.9);  // never grasped
}

// Closed fingertips press the button slowly: it counts only past press_threshold (0.02).
TEST(CoffeeScripted, ButtonCountsAsPressedOnlyPastTwoCentimetres) {
  auto env = test::coffeeEnv("coffee_button", "{end_on_success: true}");
  env->reset({0.05, 0.62}, 1);
  const Eigen::Vector3d rest = test::obsVec3(*env, "button");
  EXPECT_NEAR((rest - Eigen::Vector3d(0.05, 0.62, 0.3)).norm(), 0.0, 1e-9);
  double max_unpressed = 0;
  int steps = 0;
  bool near_paid = false;
  auto on = [&](const StepResult& r) {
    ++steps;
    const double depth = test::obsVec3(*env, "button").y() - rest.y();
    if (r.success) {
      EXPECT_GE(depth, 0.02);
    } else {
      EXPECT_LT(depth, 0.02);
      max_unpressed = std::max(max_unpressed, depth);
    }
    if (r.reward > 2.0) near_paid = true;
  };
  auto r = test::runWaypoints(
      *env,
      {
          Waypoint{at(rest + Eigen::Vector3d(0, -0.05, 0)), 1.0, 0.003},
          Waypoint{at(rest + Eigen::Vector3d(0, 0.06, 0)), 1.0, 0.0, 120, 0.1},  // 1 mm per step
      },
      on);
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_EQ(r.reason, "success");
  EXPECT_GT(max_unpressed, 0.017);  // pressed almost 2 cm without counting
  // 2 hamacher(closed, near) + 8 pressed, pressed = tolerance(|0.03 - depth|, (0, 0.005), 0.03)
  // = 0.8 at the 0.02 threshold.
  EXPECT_GT(r.reward, 8.0);
  EXPECT_LE(r.reward, 10.0);
  EXPECT_TRUE(near_paid);
}

TEST(CoffeeScripted, ButtonIgnoresAnOpenHandFarAway) {
  auto env = test::coffeeEnv("coffee_button");
  env->reset({0.0, 0.6}, 1);
  auto r = env->step({0.0, 0.0, 0.0, -1.0});
  EXPECT_LT(r.reward, 0.5);
  EXPECT_FALSE(r.success);
}

TEST(CoffeeScripted, ReachAndReturnHitTheirTargets) {
  auto reach = test::coffeeEnv("reach", "{end_on_success: true}");
  reach->resetSampled(4);
  auto r = test::runWaypoints(*reach, {Waypoint{atMug({0, 0, 0.02}), -1.0, 0.002}});
  EXPECT_TRUE(r.success);
  EXPECT_DOUBLE_EQ(r.reward, 10.0);
  EXPECT_LE((test::obsVec3(*reach, "hand") - test::obsVec3(*reach, "mug")).norm(), 0.05);

  auto ret = test::coffeeEnv("return", "{end_on_success: true}");
  const Eigen::Vector3d home(0.0, 0.4, 0.2);
  ret->resetSampled(4);
  for (std::uint64_t seed = 5; (test::obsVec3(*ret, "hand") - home).norm() < 0.15; ++seed) {
    ret->resetSampled(seed);  // the hand starts at random: pick a start far from home
  }
  auto first = ret->step({0, 0, 0, 0});
  EXPECT_LT(first.reward, 2.0);
  auto q = test::runWaypoints(*ret, {Waypoint{at(home), 0.0, 0.002}});
  EXPECT_TRUE(q.success);
  EXPECT_DOUBLE_EQ(q.reward, 10.0);
}

}  // namespace
}  // namespace mlps_sim
