#include <gtest/gtest.h>

#include <set>

#include "corridor_test_helpers.h"
#include "mlps_sim/families/course.h"

namespace mlps_sim {
namespace {

using test::CorridorObs;

// config/families/course_2b.yaml: goal then bridge, the CI course.
std::unique_ptr<Env> twoBarrierCourse() {
  return makeEnv("point", ConfigReader::fromString("{}"), "course",
                 ConfigReader::fromFile(std::string(MLPS_CONFIG_DIR) + "/families/course_2b.yaml"));
}

const CourseFamily& course(const Env& env) {
  return dynamic_cast<const CourseFamily&>(env.family());
}

// A scripted point controller for courses of doorways and bridges: through the current door
// (its x from the course's barrier list), or counter-steering across the bridge.
std::function<std::vector<double>(const CorridorObs&)> courseController(const Env& env) {
  const auto* specs = &course(env).barriers();
  return [specs](const CorridorObs& o) {
    const auto& spec =
        specs->at(std::min<size_t>(static_cast<size_t>(o.barriers), specs->size() - 1));
    Eigen::Vector2d p(o.x, o.y);
    if (spec.family == "goal") {
      Eigen::Vector2d target =
          o.y < 0.5 ? Eigen::Vector2d(spec.params[0], 1.0) : Eigen::Vector2d(0.0, 15.0);
      return test::towards(p, target, 2.0);
    }
    return std::vector<double>{std::clamp(-4.0 * o.x, -1.0, 1.0), 1.0};
  };
}

TEST(CourseFamily, PaysFivePerBarrierAndAHundredAtTheEndInOrder) {
  auto env = twoBarrierCourse();
  EXPECT_EQ(env->family().paramSpec().dim(), 0);
  EXPECT_EQ(env->horizon(), 800);
  env->resetSampled(1);
  const auto& task = test::corridorTask(*env);
  ASSERT_EQ(task.subtaskCount(), 2);
  EXPECT_EQ(task.barrier(0).family(), "goal");
  EXPECT_EQ(task.barrier(1).family(), "bridge");

  auto e = test::runEpisode(*env, courseController(*env));
  ASSERT_TRUE(e.last().success) << e.last().reason;
  EXPECT_EQ(e.last().reason, "success");
  std::vector<size_t> paid;
  for (size_t t = 0; t < e.steps.size(); ++t) {
    if (e.steps[t].reward != 0.0) paid.push_back(t);
    EXPECT_EQ(e.steps[t].subtask_done, e.steps[t].reward != 0.0) << "step " << t;
  }
  ASSERT_EQ(paid.size(), 2u);
  EXPECT_DOUBLE_EQ(e.steps[paid[0]].reward, 5.0);
  EXPECT_DOUBLE_EQ(e.steps[paid[1]].reward, 105.0);
  EXPECT_EQ(paid[1], e.steps.size() - 1);
  EXPECT_DOUBLE_EQ(e.total, 110.0);
  // Barriers count up in order; the local y switches to the next barrier's midlane.
  const size_t k = paid[0];
  EXPECT_EQ(e.steps[k].subtasks_completed, 1);
  EXPECT_EQ(e.last().subtasks_completed, 2);
  EXPECT_EQ(e.obs[k - 1].barriers, 0.0);
  EXPECT_EQ(e.obs[k].barriers, 1.0);
  EXPECT_GT(e.obs[k - 1].y, 13.0);  // near the doorway's goal, 15 past its midlane
  EXPECT_LT(e.obs[k].y, -9.0);      // at the start of the bridge, 10 before its midlane
  EXPECT_NEAR(e.obs[k].y_course, e.obs[k - 1].y_course, 0.6);  // <= 5 m/s x 0.1 s
  EXPECT_GT(e.obs.back().y_course, 25.0 + 26.0 - 1.5);
}

TEST(CourseFamily, DenseVariantAddsEachBarriersOwnReward) {
  auto env =
      test::makeEnv("point", "course",
                    "{families: [goal, bridge], order: [goal, bridge], seed: 0, reward: dense}");
  env->resetSampled(1);
  auto e = test::runEpisode(*env, courseController(*env));
  ASSERT_TRUE(e.last().success) << e.last().reason;
  int bonuses = 0;
  for (const auto& s : e.steps) bonuses += s.reward > 9.0;
  EXPECT_EQ(bonuses, 3);                     // door (+10), doorway goal (+20 +5), final (+20 +105)
  EXPECT_GT(e.last().reward, 20.0 + 105.0);  // bridge goal bonus + sparse
  EXPECT_GT(e.total, 110.0 + 30.0 + 20.0 + 40.0);  // sparse + bonuses + progress over ~50 m
}

TEST(CourseFamily, SeedFixesOrderAndParameters) {
  const char* yaml = "{families: [goal, bridge, gather], n_barriers: 10, seed: 7}";
  auto a = test::makeEnv("point", "course", yaml);
  auto b = test::makeEnv("point", "course", yaml);
  auto c = test::makeEnv("point", "course",
                         "{families: [goal, bridge, gather], n_barriers: 10, seed: 8}");
  const auto& sa = course(*a).barriers();
  const auto& sb = course(*b).barriers();
  ASSERT_EQ(sa.size(), 10u);
  EXPECT_EQ(a->horizon(), 4000);
  bool differs = false;
  std::set<std::string> seen;
  for (size_t i = 0; i < sa.size(); ++i) {
    EXPECT_EQ(sa[i].family, sb[i].family);
    EXPECT_EQ(sa[i].params, sb[i].params);
    differs |= sa[i].family != course(*c).barriers()[i].family ||
               sa[i].params != course(*c).barriers()[i].params;
    seen.insert(sa[i].family);
    // Each parameter in its family's range.
    auto family = taskFamilyRegistry().create(sa[i].family, ConfigReader::fromString("{}"));
    EXPECT_NO_THROW(family->validate(sa[i].params)) << sa[i].family;
  }
  EXPECT_TRUE(differs) << "seeds 7 and 8 drew the same course";
  EXPECT_EQ(seen, (std::set<std::string>{"goal", "bridge", "gather"})) << "every family appears";
  // The episode seed only drives reset noise: the course (scene) is the same.
  a->resetSampled(1);
  const std::string scene = a->mjcf();
  a->resetSampled(2);
  EXPECT_EQ(a->mjcf(), scene);
  const auto& task = test::corridorTask(*a);
  for (size_t i = 0; i < sa.size(); ++i)
    EXPECT_EQ(task.barrier(static_cast<int>(i)).family(), sa[i].family);
}

TEST(CourseFamily, FifteenBarriersFromFourFamiliesIncludeTheBox) {
  auto env =
      test::makeEnv("point", "course", "{families: [goal, bridge, gather, box], n_barriers: 15}");
  std::set<std::string> seen;
  for (const auto& s : course(*env).barriers()) seen.insert(s.family);
  EXPECT_EQ(seen.size(), 4u);
  EXPECT_EQ(env->horizon(), 6000);
  env->resetSampled(3);
  EXPECT_EQ(test::corridorTask(*env).subtaskCount(), 15);
  for (int t = 0; t < 5; ++t) EXPECT_FALSE(env->step({0.0, 1.0}).done);
}

TEST(CourseFamily, RejectsBadConfigNamingTheKey) {
  auto expectError = [](const std::string& yaml, const std::string& needle) {
    try {
      test::makeEnv("point", "course", yaml);
      ADD_FAILURE() << "expected a ConfigError for " << yaml;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError("{families: [goal, coffee_push]}", "valid barrier families: goal, bridge");
  expectError("{families: [goal], goal: {corridor: {half_width: 5}}}", "family.goal.corridor");
  expectError("{families: [goal], order: [goal, box]}", "family.order");
  expectError("{families: [goal], goal: {door_width: 50}}", "family.goal.door_width");
  expectError("{families: [goal], reward: shaped}", "valid choices: sparse, dense");
  expectError("{families: [goal], barriers: 3}", "family.barriers");
}

TEST(GoalSmoothFamily, FiveDoorsMoveLinearlyAndPaySparse) {
  auto env = test::makeEnv("point", "goal_smooth");
  const auto& specs = course(*env).barriers();
  ASSERT_EQ(specs.size(), 5u);
  const double expected[] = {7.5, 6.5, 5.5, 4.5, 3.5};
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(specs[i].family, "goal");
    EXPECT_DOUBLE_EQ(specs[i].params[0], expected[i]);
  }
  EXPECT_EQ(env->horizon(), 2000);
  env->resetSampled(1);
  auto e = test::runEpisode(*env, courseController(*env));
  ASSERT_TRUE(e.last().success) << e.last().reason;
  int done_flags = 0;
  for (const auto& s : e.steps) done_flags += s.subtask_done;
  EXPECT_EQ(done_flags, 5);
  EXPECT_DOUBLE_EQ(e.total, 5 * 5.0 + 100.0);
}

}  // namespace
}  // namespace mlps_sim
