#include <gtest/gtest.h>

#include "corridor_test_helpers.h"
#include "mlps_sim/families/box.h"

namespace mlps_sim {
namespace {

using test::CorridorObs;

// Defaults (config/families/box.yaml), observation frame (y relative to the gap centre): box
// centre starts at (0, -4), the gap spans y in +-1.05 (2.1 long, 1.3 deep), goal at (0, 8).
constexpr double kGapHalf = 1.05, kGoalY = 8.0, kBoxHeight = 1.3, kGapDepth = 1.3;

const BoxBarrier& boxBarrier(const Env& env) {
  return dynamic_cast<const BoxBarrier&>(test::corridorTask(env).barrier(0));
}

TEST(BoxFamily, IsADiscreteSkill) {
  auto env = test::makeEnv("point", "box");
  EXPECT_EQ(env->family().paramSpec().dim(), 0);
  EXPECT_EQ(env->horizon(), 500);
  EXPECT_NO_THROW(env->resetSampled(1));
  EXPECT_TRUE(env->params().empty());
}

TEST(BoxFamily, TheEmptyGapCannotBeCrossed) {
  // The box moved out of the way, before a shorter chute.
  auto env = test::makeEnv("point", "box", "{box_x: -6.0, chute_start: 7.0}");
  // Slowly up to the edge and in, or at full speed from the start: the robot falls in either way.
  for (bool fast : {false, true}) {
    SCOPED_TRACE(fast ? "full speed" : "slow");
    env->reset({}, 1);
    bool near_edge = false;
    auto e = test::runEpisode(*env, [&](const CorridorObs& o) {
      if (fast) return std::vector<double>{0.0, 1.0};
      near_edge |= o.y > -kGapHalf - 0.8;
      return test::towards({o.x, o.y}, {0.0, near_edge ? kGoalY : -kGapHalf - 1.0}, 2.0);
    });
    EXPECT_FALSE(e.last().success);
    EXPECT_EQ(e.last().reason, "fell");
    EXPECT_FALSE(boxBarrier(*env).boxPlaced());
    for (const auto& o : e.obs) EXPECT_LT(o.y, kGapHalf + 0.5);
    for (const auto& s : e.steps) EXPECT_LT(s.reward, 5.0);
  }
}

TEST(BoxFamily, ThePushedBoxFillsTheGapAndCarriesTheRobotAcross) {
  auto env = test::makeEnv("point", "box");
  env->reset({}, 2);
  const BoxBarrier& box = boxBarrier(*env);
  int phase = 0, placed_at = -1, t = 0;
  auto e = test::runEpisode(*env, [&](const CorridorObs& o) {
    Eigen::Vector2d p(o.x, o.y);
    std::vector<double> a;
    if (phase == 0) {  // behind the box
      a = test::towards(p, {0.0, -6.0}, 2.0);
      if ((p - Eigen::Vector2d(0.0, -6.0)).norm() < 0.2) phase = 1;
    } else if (phase == 1) {  // push it, not too fast, until it drops in
      a = test::towards(p, {0.0, kGoalY}, 2.0);
      a[1] = std::min(a[1], 0.5);
      if (box.boxPlaced()) {
        phase = 2;
        placed_at = t;
      }
    } else if (phase == 2) {  // back off while it settles
      a = test::towards(p, {0.0, -2.0}, 2.0);
      if (t - placed_at > 40) phase = 3;
    } else {
      a = test::towards(p, {0.0, kGoalY}, 2.0);
    }
    ++t;
    return a;
  });
  ASSERT_TRUE(e.last().success) << e.last().reason;
  ASSERT_GE(placed_at, 0);
  // The box bonus on the step the box dropped in; the goal bonus at the end.
  EXPECT_GT(e.steps[placed_at - 1].reward, 9.0);
  EXPECT_GT(e.last().reward, 20.0);
  // Flush with the floor, inside the gap.
  Eigen::Vector3d b = box.boxLocal(env->data());
  EXPECT_NEAR(b.z(), kBoxHeight / 2 - kGapDepth, 0.05);
  EXPECT_NEAR(b.y(), 10.0, kGapHalf);
}

TEST(BoxFamily, ValidatesItsGeometry) {
  EXPECT_THROW(test::makeEnv("point", "box", "{box_x: -6.0}"), ConfigError);  // box in a wall
  try {
    test::makeEnv("point", "box", "{box_length: 3.0}");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("family.box_length"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("gap_length"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mlps_sim
