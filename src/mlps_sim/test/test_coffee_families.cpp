// Coffee families: every family resets and steps with the gripper, names its observation
// entries, is deterministic per seed, and rejects bad input.
#include <gtest/gtest.h>

#include <cmath>

#include "coffee_test_helpers.h"

namespace mlps_sim {
namespace {

const std::vector<std::string> kFamilies{"coffee_push", "coffee_pull", "coffee_button", "reach",
                                         "return",      "make_coffee", "coffee_smooth"};

TEST(CoffeeFamilies, EachResetsAndStepsWithNamedEntries) {
  for (const auto& name : kFamilies) {
    SCOPED_TRACE(name);
    auto env = test::coffeeEnv(name);
    const auto& obs = env->resetSampled(7);
    const auto& l = env->layout();
    EXPECT_EQ(l.entry("hand").size, 3);
    EXPECT_EQ(l.entry("grip").size, 1);
    EXPECT_EQ(l.entry("mug").size, 3);
    EXPECT_EQ(l.entry("mug_quat").size, 4);
    EXPECT_EQ(l.entry("hand").start, 0);  // the encoder's state dims for this domain
    ASSERT_EQ(static_cast<int>(obs.size()), l.size());
    EXPECT_EQ(env->horizon(), name == "make_coffee" ? 2500 : name == "coffee_smooth" ? 6000 : 500);
    // The mug rests upright on the table, the gripper opens.
    EXPECT_NEAR(test::obsVec3(*env, "mug").z(), 0.035, 0.005);
    EXPECT_NEAR(obs[l.entry("mug_quat").start], 1.0, 1e-6);
    EXPECT_DOUBLE_EQ(obs[l.entry("grip").start], 1.0);
    const Eigen::Vector3d hand0 = test::obsVec3(*env, "hand");
    StepResult r;
    for (int t = 0; t < 20; ++t) r = env->step({0.0, -1.0, 0.0, 1.0});  // toward the robot, close
    for (int t = 0; t < 10; ++t) r = env->step({0.0, 0.0, 0.0, 1.0});   // the weld catches up
    EXPECT_FALSE(r.done) << r.reason;
    EXPECT_NEAR(test::obsVec3(*env, "hand").y(), std::max(hand0.y() - 0.2, 0.35), 0.01);
    EXPECT_LT(env->observation()[l.entry("grip").start], 0.1);
    for (double v : env->observation()) EXPECT_TRUE(std::isfinite(v));
  }
}

TEST(CoffeeFamilies, ComposedFamiliesCarryTheSubtaskLabel) {
  auto env = test::coffeeEnv("make_coffee");
  const auto& obs = env->resetSampled(0);
  const auto& e = env->layout().entry("subtask");
  ASSERT_EQ(e.size, 5);  // push, button, return, reach, pull
  EXPECT_EQ(obs[e.start], 1.0);
  for (int i = 1; i < 5; ++i) EXPECT_EQ(obs[e.start + i], 0.0);
  auto smooth = test::coffeeEnv("coffee_smooth");
  smooth->resetSampled(0);
  EXPECT_EQ(smooth->layout().entry("subtask").size, 2);
  EXPECT_EQ(smooth->family().paramSpec().dim(), 0);
  EXPECT_EQ(smooth->task().subtaskCount(), 12);
}

TEST(CoffeeFamilies, DiscreteSkillsHaveNoHiddenParameter) {
  for (const char* name : {"reach", "return", "make_coffee"}) {
    EXPECT_EQ(test::coffeeEnv(name)->family().paramSpec().dim(), 0) << name;
  }
  EXPECT_EQ(test::coffeeEnv("coffee_push")->family().paramSpec().names,
            (std::vector<std::string>{"goal_x", "goal_y"}));
  EXPECT_EQ(test::coffeeEnv("coffee_button")->family().paramSpec().names,
            (std::vector<std::string>{"button_x", "button_y"}));
}

TEST(CoffeeFamilies, SameSeedSameEpisode) {
  for (const auto& name : kFamilies) {
    SCOPED_TRACE(name);
    auto a = test::coffeeEnv(name), b = test::coffeeEnv(name);
    EXPECT_EQ(a->resetSampled(42), b->resetSampled(42));
    EXPECT_EQ(a->params(), b->params());
    Rng rng(5);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int t = 0; t < 60; ++t) {
      std::vector<double> act{u(rng), u(rng), u(rng), u(rng)};
      auto ra = a->step(act), rb = b->step(act);
      ASSERT_EQ(a->observation(), b->observation()) << "t=" << t;
      ASSERT_EQ(ra.reward, rb.reward);
      if (ra.done) break;
    }
    // A different seed moves the mug (push, reach, return) or the task (sampled params).
    if (name == "coffee_push" || name == "reach" || name == "return") {
      auto c = test::coffeeEnv(name);
      c->resetSampled(43);
      EXPECT_NE(c->observation(), a->resetSampled(42));
    }
  }
}

TEST(CoffeeFamilies, PushMugStartsAwayFromTheGoalAndHandAboveIt) {
  auto env = test::coffeeEnv("coffee_push");
  for (std::uint64_t seed = 0; seed < 30; ++seed) {
    env->reset({0.0, 0.70}, seed);
    const Eigen::Vector3d mug = test::obsVec3(*env, "mug"), hand = test::obsVec3(*env, "hand");
    EXPECT_GE((mug.head<2>() - Eigen::Vector2d(0.0, 0.70)).norm(), 0.15);
    EXPECT_NEAR((hand.head<2>() - mug.head<2>()).norm(), 0.0, 0.002);
    EXPECT_GT(hand.z(), mug.z() + 0.1);
  }
}

// hold_mug_fraction: a button, return or pull episode can start where a push leaves the hand, the
// mug in the closed grip (what a skill chained after a push meets in make-coffee).
TEST(CoffeeFamilies, HoldMugFractionStartsWithTheMugInTheGrip) {
  for (const std::string family : {"coffee_button", "return", "coffee_pull"}) {
    SCOPED_TRACE(family);
    auto held = test::coffeeEnv(family, "{hold_mug_fraction: 1.0}");
    auto home = test::coffeeEnv(family, "{hold_mug_fraction: 0.0}");
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      held->resetSampled(seed);
      const Eigen::Vector3d mug = test::obsVec3(*held, "mug"), hand = test::obsVec3(*held, "hand");
      EXPECT_LT((hand.head<2>() - mug.head<2>()).norm(), 0.015);
      EXPECT_NEAR(mug.z(), 0.035, 0.01);  // standing on the table, not knocked over
      EXPECT_LT(held->observation()[held->layout().entry("grip").start], 0.9);  // closed on it
      // Lifting the hand lifts the mug: it is held, not just touched.
      for (int t = 0; t < 10; ++t) held->step({0.0, 0.0, 0.5, 1.0});
      EXPECT_GT(test::obsVec3(*held, "mug").z(), mug.z() + 0.01);
      home->resetSampled(seed);
      EXPECT_GT((test::obsVec3(*home, "hand") - test::obsVec3(*home, "mug")).norm(), 0.1);
    }
  }
  try {
    test::coffeeEnv("coffee_button", "{hold_mug_fraction: 1.5}");
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("hold_mug_fraction"), std::string::npos) << e.what();
  }
}

// near_mug_fraction: a pull episode can start where a reach leaves the hand (just above the mug,
// fingers open), the rest 12 cm above it as before; nothing knocked over by the start.
TEST(CoffeeFamilies, NearMugFractionStartsTheHandWhereAReachLeavesIt) {
  auto near = test::coffeeEnv("coffee_pull", "{near_mug_fraction: 1.0}");
  auto above = test::coffeeEnv("coffee_pull", "{near_mug_fraction: 0.0}");
  auto half = test::coffeeEnv("coffee_pull", "{near_mug_fraction: 0.5}");
  int near_starts = 0;
  for (std::uint64_t seed = 0; seed < 20; ++seed) {
    near->resetSampled(seed);
    const Eigen::Vector3d d = test::obsVec3(*near, "hand") - test::obsVec3(*near, "mug");
    EXPECT_LE(d.head<2>().cwiseAbs().maxCoeff(), 0.025 + 1e-3);
    EXPECT_GT(d.z(), 0.033 - 2e-3);
    EXPECT_LT(d.z(), 0.048 + 2e-3);
    EXPECT_NEAR(test::obsVec3(*near, "mug").z(), 0.035, 0.005);  // standing, untouched
    above->resetSampled(seed);
    const Eigen::Vector3d a = test::obsVec3(*above, "hand") - test::obsVec3(*above, "mug");
    EXPECT_NEAR(a.z(), 0.12, 0.005);
    half->resetSampled(seed);
    const double z = (test::obsVec3(*half, "hand") - test::obsVec3(*half, "mug")).z();
    near_starts += z < 0.06;
  }
  EXPECT_GT(near_starts, 3);
  EXPECT_LT(near_starts, 17);
  try {
    test::coffeeEnv("coffee_pull", "{near_mug_height: [0.01, 0.05]}");
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("near_mug_height"), std::string::npos) << e.what();
  }
}

// hold_mug_lift: the held mug starts lifted off the table, as the learned push leaves it
// (1.6 cm in make-coffee; docs/experiments/coffee_skills.md), still upright and in the grip.
TEST(CoffeeFamilies, HoldMugLiftStartsWithTheMugCarried) {
  for (const std::string family : {"coffee_button", "return"}) {
    SCOPED_TRACE(family);
    auto env = test::coffeeEnv(family, "{hold_mug_fraction: 1.0, hold_mug_lift: [0.015, 0.03]}");
    for (std::uint64_t seed = 0; seed < 5; ++seed) {
      env->resetSampled(seed);
      const int q = env->layout().entry("mug_quat").start;
      const Eigen::Vector3d mug = test::obsVec3(*env, "mug");
      EXPECT_GT(mug.z(), 0.035 + 0.01);
      EXPECT_LT(mug.z(), 0.035 + 0.035);
      const auto& o = env->observation();
      EXPECT_GT(1.0 - 2.0 * (o[q + 1] * o[q + 1] + o[q + 2] * o[q + 2]), std::cos(0.2));  // upright
      // Held: it stays up while the fingers stay closed, and drops when they open.
      for (int t = 0; t < 10; ++t) env->step({0.0, 0.0, 0.0, 1.0});
      EXPECT_GT(test::obsVec3(*env, "mug").z(), 0.035 + 0.008);
      for (int t = 0; t < 30; ++t) env->step({0.0, 0.0, 0.0, -1.0});
      EXPECT_LT(test::obsVec3(*env, "mug").z(), 0.035 + 0.005);
    }
  }
  try {
    test::coffeeEnv("coffee_button", "{hold_mug_lift: [0.03, 0.01]}");
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("hold_mug_lift"), std::string::npos) << e.what();
  }
}

TEST(CoffeeFamilies, RejectsOutOfRangeParameterNamingItsRange) {
  auto env = test::coffeeEnv("coffee_push");
  try {
    env->reset({0.0, 0.9}, 1);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("goal_y"), std::string::npos) << m;
    EXPECT_NE(m.find("[0.7, 0.79]"), std::string::npos) << m;
  }
  auto button = test::coffeeEnv("coffee_button");
  EXPECT_THROW(button->reset({0.2, 0.6}, 1), ConfigError);
  EXPECT_THROW(button->reset({0.0}, 1), ConfigError);  // wrong count
}

TEST(CoffeeFamilies, RejectsBadActions) {
  auto env = test::coffeeEnv("coffee_push");
  env->resetSampled(1);
  const auto before = env->observation();
  try {
    env->step({0.0, 0.0, 0.0});
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("expects 4"), std::string::npos) << e.what();
  }
  EXPECT_THROW(env->step({0.0, NAN, 0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(env->step({0.0, 0.0, INFINITY, 0.0}), std::invalid_argument);
  EXPECT_EQ(env->observation(), before);
  EXPECT_EQ(env->episodeStep(), 0);
}

TEST(CoffeeFamilies, ActionsAreClippedAndScaledAndTheWorkspaceHolds) {
  auto env = test::coffeeEnv("reach");
  env->resetSampled(1);
  const Eigen::Vector3d h0 = test::obsVec3(*env, "hand");
  for (int t = 0; t < 10; ++t) env->step({5.0, 0.0, 0.0, 0.0});  // clipped to 1: 1 cm a step
  for (int t = 0; t < 10; ++t) env->step({0.0, 0.0, 0.0, 0.0});
  EXPECT_NEAR(test::obsVec3(*env, "hand").x() - h0.x(), 0.10, 0.01);
  for (int t = 0; t < 100; ++t) env->step({0.0, -1.0, -1.0, 0.0});
  const Eigen::Vector3d h = test::obsVec3(*env, "hand");
  EXPECT_NEAR(h.y(), 0.35, 0.005);  // workspace_low
  EXPECT_NEAR(h.z(), 0.02, 0.005);
}

TEST(CoffeeFamilies, RejectsBadConfigNamingTheKey) {
  auto expectKey = [](const std::string& family, const std::string& yaml, const std::string& key) {
    try {
      test::coffeeEnv(family, yaml);
      ADD_FAILURE() << "expected a ConfigError for " << yaml;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
    }
  };
  expectKey("coffee_push", "{goal_y_range: [0.8, 0.7]}", "goal_y_range");
  expectKey("coffee_push", "{scene: {mug_radius: 0.2}}", "scene.mug_radius");
  expectKey("coffee_button", "{typo: 1}", "typo");
  expectKey("make_coffee", "{order: [pull, push, button, return, reach]}", "order");
  expectKey("make_coffee", "{reward: lots}", "reward");
  expectKey("coffee_smooth", "{start: [0.9, 0.57]}", "start");
  try {
    mlps_sim::makeEnv("gripper", ConfigReader::fromString("{workspace_low: [0, 0]}", "robot"),
                      "reach", ConfigReader::fromString("{}", "family"));
    ADD_FAILURE() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("robot.workspace_low"), std::string::npos) << e.what();
  }
}

TEST(CoffeeFamilies, OtherRobotsRunWithTheirBaseAsTheHand) {
  auto env = test::makeEnv("point", "coffee_push");
  env->resetSampled(1);
  const auto& o = env->observation();
  const Eigen::Vector3d base = env->robot().basePosition(env->data());
  EXPECT_EQ(test::obsVec3(*env, "hand"), base);
  EXPECT_EQ(o[env->layout().entry("grip").start], 1.0);  // no fingers: always open
}

}  // namespace
}  // namespace mlps_sim

namespace mlps_sim {
namespace {

// The coffee YAML files restate the struct defaults (one place for each number).
TEST(CoffeeFamilies, ConfigFilesMatchTheStructDefaults) {
  for (const auto& name : kFamilies) {
    SCOPED_TRACE(name);
    auto from_file = mlps_sim::makeEnv(
        "gripper", ConfigReader::fromFile(std::string(MLPS_CONFIG_DIR) + "/robots/gripper.yaml"),
        name, ConfigReader::fromFile(std::string(MLPS_CONFIG_DIR) + "/families/" + name + ".yaml"));
    auto defaults = test::coffeeEnv(name);
    EXPECT_EQ(from_file->resetSampled(3), defaults->resetSampled(3));
    EXPECT_EQ(from_file->horizon(), defaults->horizon());
    EXPECT_EQ(from_file->family().paramSpec().lower, defaults->family().paramSpec().lower);
    EXPECT_EQ(from_file->family().paramSpec().upper, defaults->family().paramSpec().upper);
    EXPECT_EQ(from_file->mjcf(), defaults->mjcf());
    for (int t = 0; t < 20; ++t) {
      ASSERT_EQ(from_file->step({0.3, -0.2, 0.1, 1.0}).reward,
                defaults->step({0.3, -0.2, 0.1, 1.0}).reward);
    }
  }
}

}  // namespace
}  // namespace mlps_sim
