// make_coffee: a scripted run advances the subtasks in order (push, button, return, reach,
// pull), pays each stage once and the final bonus at the end; coffee_smooth chains its targets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "coffee_test_helpers.h"
#include "mlps_sim/families/make_coffee.h"

namespace mlps_sim {
namespace {

using test::at;
using test::atMug;
using test::mugTo;
using test::Waypoint;

TEST(MakeCoffee, ConfigSeedFixesTheSetup) {
  auto a = test::coffeeEnv("make_coffee", "{seed: 3}");
  auto b = test::coffeeEnv("make_coffee", "{seed: 3}");
  auto c = test::coffeeEnv("make_coffee", "{seed: 4}");
  auto setup = [](const Env& e) {
    return dynamic_cast<const MakeCoffeeFamily&>(e.family()).setup();
  };
  EXPECT_EQ(setup(*a).push_goal, setup(*b).push_goal);
  EXPECT_EQ(setup(*a).pull_goal, setup(*b).pull_goal);
  EXPECT_NE(setup(*a).push_goal, setup(*c).push_goal);
  const auto s = setup(*a);
  EXPECT_EQ(s.order, (std::vector<std::string>{"push", "button", "return", "reach", "pull"}));
  EXPECT_NEAR(s.machine.y() - s.push_goal.y(), 0.22, 1e-12);
  EXPECT_GE((s.mug_start - s.push_goal).norm(), 0.15);
  // Reset seeds do not change the task: the mug always starts at the configured place.
  EXPECT_EQ(a->resetSampled(1), a->resetSampled(2));
  // A shuffled order keeps push before button before pull.
  for (unsigned long seed = 0; seed < 10; ++seed) {
    auto e =
        test::coffeeEnv("make_coffee", "{shuffle_order: true, seed: " + std::to_string(seed) + "}");
    const auto& o = setup(*e).order;
    auto pos = [&](const char* k) { return std::find(o.begin(), o.end(), k) - o.begin(); };
    EXPECT_LT(pos("push"), pos("button"));
    EXPECT_LT(pos("button"), pos("pull"));
  }
}

TEST(MakeCoffee, ScriptedRunAdvancesSubtasksInOrderAndPaysEachOnce) {
  auto env = test::coffeeEnv("make_coffee", "{seed: 1}");
  env->resetSampled(0);
  const auto& s = dynamic_cast<const MakeCoffeeFamily&>(env->family()).setup();
  const Eigen::Vector3d push(s.push_goal.x(), s.push_goal.y(), 0.035);
  const Eigen::Vector3d pull(s.pull_goal.x(), s.pull_goal.y(), 0.035);
  const int label = env->layout().entry("subtask").start;
  const int done_at = env->layout().entry("subtasks_done").start;
  std::vector<int> labels_seen;   // current one-hot index after each step
  std::vector<int> completed_at;  // subtasks_completed when a subtask finished
  double total = 0;
  auto on = [&](const StepResult& r) {
    total += r.reward;
    if (r.subtask_done) {
      completed_at.push_back(r.subtasks_completed);
      EXPECT_GE(r.reward, 5.0);
    } else {
      EXPECT_EQ(r.reward, 0.0);  // sparse
    }
    const auto& o = env->observation();
    int cur = -1;
    for (int i = 0; i < 5; ++i)
      if (o[label + i] == 1.0) cur = i;
    if (labels_seen.empty() || labels_seen.back() != cur) labels_seen.push_back(cur);
    EXPECT_EQ(o[done_at], r.subtasks_completed);
  };
  const Eigen::Vector3d button(s.push_goal.x(), s.push_goal.y(), 0.3);
  auto r = test::runWaypoints(
      *env,
      {
          // push: grasp and carry under the spout, let go, back out in front of the machine
          Waypoint{atMug({0, 0, 0}), -1.0},
          Waypoint{atMug({0, 0, 0}), 1.0, 0.0, 10},
          Waypoint{mugTo(push), 1.0, 0.003, 0, 0.3},
          Waypoint{[](const Env& e) { return test::obsVec3(e, "hand"); }, -1.0, 0.0, 10},  // let go
          Waypoint{atMug({0, 0, 0.1}), -1.0},  // lift clear of the mug
          Waypoint{at(push + Eigen::Vector3d(0, -0.12, 0.1)), -1.0},
          // button: up in front of it, press with closed fingers
          Waypoint{at(button + Eigen::Vector3d(0, -0.05, 0)), 1.0, 0.003},
          Waypoint{at(button + Eigen::Vector3d(0, 0.05, 0)), 1.0, 0.003, 0, 0.3},
          Waypoint{at(button + Eigen::Vector3d(0, -0.08, 0)), 1.0},
          // return home
          Waypoint{at({0.0, 0.4, 0.2}), -1.0, 0.003},
          // reach: above the mug, then down to it
          Waypoint{atMug({0, 0, 0.12}), -1.0, 0.005},
          Waypoint{atMug({0, 0, 0}), -1.0, 0.003},
          // pull: grasp and carry to the target
          Waypoint{atMug({0, 0, 0}), 1.0, 0.0, 10},
          Waypoint{mugTo(pull), 1.0, 0.003, 0, 0.3},
      },
      on);
  EXPECT_TRUE(r.done);
  EXPECT_TRUE(r.success) << r.reason;
  EXPECT_EQ(r.subtasks_completed, 5);
  EXPECT_EQ(completed_at, (std::vector<int>{1, 2, 3, 4, 5}));
  EXPECT_EQ(labels_seen, (std::vector<int>{0, 1, 2, 3, 4}));  // push, button, return, reach, pull
  EXPECT_DOUBLE_EQ(total, 5 * 5.0 + 100.0);
  EXPECT_DOUBLE_EQ(r.reward, 5.0 + 100.0);
}

// A push, then the mug dragged 12 cm aside before the press: the button pays only with the mug
// under the spout (what an HPS policy over learned skills did, docs/experiments/coffee_skills.md),
// unless button_needs_mug is off.
TEST(MakeCoffee, TheButtonCountsOnlyWithTheMugUnderTheSpout) {
  for (const bool needs_mug : {true, false}) {
    SCOPED_TRACE(needs_mug);
    auto env = test::coffeeEnv("make_coffee", std::string("{seed: 1, button_needs_mug: ") +
                                                  (needs_mug ? "true" : "false") + "}");
    env->resetSampled(0);
    const auto& s = dynamic_cast<const MakeCoffeeFamily&>(env->family()).setup();
    const Eigen::Vector3d push(s.push_goal.x(), s.push_goal.y(), 0.035);
    const Eigen::Vector3d aside = push + Eigen::Vector3d(0, -0.12, 0);  // out in front
    const Eigen::Vector3d button(s.push_goal.x(), s.push_goal.y(), 0.3);
    auto hand = [](const Env& e) { return test::obsVec3(e, "hand"); };
    const double rest_y = test::obsVec3(*env, "button").y();
    double travel = 0.0;  // of the button tip along +y
    auto on = [&](const StepResult&) {
      travel = std::max(travel, test::obsVec3(*env, "button").y() - rest_y);
    };
    const StepResult r = test::runWaypoints(
        *env,
        {
            Waypoint{atMug({0, 0, 0}), -1.0},  // push, as the scripted run above
            Waypoint{atMug({0, 0, 0}), 1.0, 0.0, 10},
            Waypoint{mugTo(push), 1.0, 0.003, 0, 0.3},
            Waypoint{hand, -1.0, 0.0, 10},  // let go, grasp it afresh, drag it aside
            Waypoint{atMug({0, 0, 0}), -1.0},
            Waypoint{atMug({0, 0, 0}), 1.0, 0.0, 10},
            Waypoint{mugTo(aside), 1.0, 0.003, 0, 0.3},
            Waypoint{hand, -1.0, 0.0, 10},
            Waypoint{atMug({0, 0, 0.1}), -1.0},
            Waypoint{at(push + Eigen::Vector3d(0, -0.12, 0.1)), -1.0},
            Waypoint{at(button + Eigen::Vector3d(0, -0.05, 0)), 1.0, 0.003},
            Waypoint{at(button + Eigen::Vector3d(0, 0.05, 0)), 1.0, 0.003, 0, 0.3},
            Waypoint{at(button + Eigen::Vector3d(0, -0.08, 0)), 1.0},
        },
        on);
    EXPECT_GT((test::obsVec3(*env, "mug") - push).norm(), 0.1);  // the mug stayed aside
    EXPECT_GE(travel, 0.02);                                     // and the button was pressed
    EXPECT_EQ(r.subtasks_completed, needs_mug ? 1 : 2);
  }
}

// A mug knocked over has spilled: make_coffee ends the episode there (reason mug_tipped) rather
// than pay a press over it, as a pilot policy over learned skills found (a button that let go of
// the mug by tipping it; docs/experiments/coffee_skills.md). With the check off it goes on.
TEST(MakeCoffee, ATippedMugEndsTheEpisode) {
  for (const bool checked : {true, false}) {
    SCOPED_TRACE(checked);
    auto env = test::coffeeEnv(
        "make_coffee", std::string("{seed: 1, max_mug_tilt_deg: ") + (checked ? "45" : "0") + "}");
    env->resetSampled(0);
    const int q = env->layout().entry("mug_quat").start;
    double max_tilt = 0.0;  // degrees from upright
    auto on = [&](const StepResult&) {
      const auto& o = env->observation();
      const double c = 1.0 - 2.0 * (o[q + 1] * o[q + 1] + o[q + 2] * o[q + 2]);
      max_tilt = std::max(max_tilt, std::acos(std::clamp(c, -1.0, 1.0)) * 180.0 / M_PI);
    };
    const Eigen::Vector3d mug = test::obsVec3(*env, "mug");
    auto fixed = [&](const Eigen::Vector3d& d) { return at(mug + d); };
    // Grasped, lifted, swung sideways and let go in flight: the mug lands on its side.
    const StepResult r = test::runWaypoints(*env,
                                            {
                                                Waypoint{fixed({0, 0, 0}), -1.0},
                                                Waypoint{fixed({0, 0, 0}), 1.0, 0.0, 10},
                                                Waypoint{fixed({0, 0, 0.15}), 1.0},
                                                Waypoint{fixed({0.15, 0, 0.15}), 1.0, 0.0, 20},
                                                Waypoint{fixed({0, 0, 0.15}), -1.0, 0.0, 40},
                                            },
                                            on);
    EXPECT_GT(max_tilt, 45.0);
    EXPECT_FALSE(r.success);
    EXPECT_EQ(r.done, checked) << r.reason;
    EXPECT_EQ(r.reason, checked ? "mug_tipped" : "");
  }
}

TEST(MakeCoffee, ExplicitSceneOverridesTheSeedWithinTheRanges) {
  auto env = test::coffeeEnv("make_coffee", "{push_goal: [0.01, 0.73], pull_goal: [-0.05, 0.6]}");
  const auto& s = dynamic_cast<const MakeCoffeeFamily&>(env->family()).setup();
  EXPECT_EQ(s.push_goal, Eigen::Vector2d(0.01, 0.73));
  EXPECT_EQ(s.pull_goal, Eigen::Vector2d(-0.05, 0.6));
  EXPECT_NEAR(s.machine.y(), 0.95, 1e-12);
  env->resetSampled(0);
  EXPECT_NEAR(test::obsVec3(*env, "button").y(), 0.73, 1e-9);
  try {
    test::coffeeEnv("make_coffee", "{pull_goal: [0.0, 0.9]}");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("pull_goal"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("y in [0.55, 0.65]"), std::string::npos) << e.what();
  }
}

TEST(MakeCoffee, DenseRewardAddsTheCurrentSubtasksShapedReward) {
  auto env = test::coffeeEnv("make_coffee", "{seed: 1, reward: dense}");
  env->resetSampled(0);
  auto r = env->step({0, 0, -1, -1});
  EXPECT_GT(r.reward, 0.0);
  EXPECT_LT(r.reward, 5.0);
}

TEST(CoffeeSmooth, TargetsMoveSmoothlyAndAlternatePushAndPull) {
  auto env = test::coffeeEnv("coffee_smooth");
  env->resetSampled(0);
  const auto& task = env->task();
  ASSERT_EQ(task.subtaskCount(), 12);
  Eigen::Vector3d prev_pull(1e9, 0, 0);
  for (int i = 0; i < 12; ++i) {
    const auto& t = dynamic_cast<const CoffeeTask&>(task).subtask(i);
    EXPECT_EQ(t.kind(), i % 2 == 0 ? "push" : "pull");
    const Eigen::Vector3d g = *t.goal();
    if (i % 2 == 1) {
      EXPECT_LT(g.x(), prev_pull.x());  // x sweeps across the table
      prev_pull = g;
    }
    if (i > 0) {
      EXPECT_GT((g - *dynamic_cast<const CoffeeTask&>(task).subtask(i - 1).goal()).norm(), 0.12);
    }
  }
  // A scripted first push pays the subtask bonus and advances the label to pull.
  const Eigen::Vector3d g0 = *dynamic_cast<const CoffeeTask&>(task).subtask(0).goal();
  StepResult last;
  auto r = test::runWaypoints(*env,
                              {
                                  Waypoint{atMug({0, 0, 0}), -1.0},
                                  Waypoint{atMug({0, 0, 0}), 1.0, 0.0, 10},
                                  Waypoint{mugTo(g0), 1.0, 0.003, 0, 0.3},
                              },
                              [&](const StepResult& s) {
                                if (s.subtask_done) last = s;
                              });
  EXPECT_TRUE(last.subtask_done);
  EXPECT_EQ(last.subtasks_completed, 1);
  EXPECT_DOUBLE_EQ(last.reward, 5.0);
  const int label = env->layout().entry("subtask").start;
  EXPECT_EQ(env->observation()[label + 1], 1.0);  // now pull
  EXPECT_FALSE(r.success);
}

}  // namespace
}  // namespace mlps_sim
