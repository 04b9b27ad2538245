#include <gtest/gtest.h>

#include "corridor_test_helpers.h"

namespace mlps_sim {
namespace {

using test::CorridorObs;

// Defaults (config/families/gather.yaml), in the observation frame (y relative to the midlane 8):
// coin 1 at y = -3, coin 2 at y = +3, goal at (0, 8).
constexpr double kCoin1Y = -3.0, kCoin2Y = 3.0, kGoalY = 8.0;

// Visits the waypoints in order (each within 0.3), then holds the last one.
struct Waypoints {
  std::vector<Eigen::Vector2d> points;
  size_t next = 0;
  std::vector<double> operator()(const CorridorObs& o) {
    Eigen::Vector2d p(o.x, o.y);
    if (next + 1 < points.size() && (p - points[next]).norm() < 0.3) ++next;
    return test::towards(p, points[next], 2.0);
  }
};

TEST(GatherFamily, CoinsCountOnlyInOrder) {
  auto env = test::makeEnv("point", "gather");
  env->reset({-3.0, 3.0}, 1);
  Waypoints w{{{3.0, kCoin2Y}, {-3.0, kCoin1Y}, {3.0, kCoin2Y}, {0.0, kGoalY}}};
  auto e = test::runEpisode(*env, std::ref(w));
  ASSERT_TRUE(e.last().success) << e.last().reason;

  std::vector<size_t> bonus_steps;
  for (size_t t = 0; t < e.steps.size(); ++t)
    if (e.steps[t].reward > 5.0) bonus_steps.push_back(t);
  ASSERT_EQ(bonus_steps.size(), 3u) << "coin 1, coin 2, goal";
  // The first visit to coin 2 (before coin 1) earned nothing and counted nothing.
  size_t first_at_coin2 = 0;
  while ((Eigen::Vector2d(e.obs[first_at_coin2].x, e.obs[first_at_coin2].y) -
          Eigen::Vector2d(3.0, kCoin2Y))
             .norm() > 0.5)
    ++first_at_coin2;
  EXPECT_LT(first_at_coin2, bonus_steps[0]);
  EXPECT_EQ(e.obs[first_at_coin2].coins, 0.0);
  // Coin 1 (+10) near (-3, -3), then coin 2 (+10) near (3, 3), then the goal (+20).
  const auto& c1 = e.obs[bonus_steps[0]];
  EXPECT_NEAR(e.steps[bonus_steps[0]].reward, 10.0, 1.0);
  EXPECT_LT((Eigen::Vector2d(c1.x, c1.y) - Eigen::Vector2d(-3.0, kCoin1Y)).norm(), 1.0);
  EXPECT_EQ(c1.coins, 1.0);
  EXPECT_EQ(e.obs[bonus_steps[0] - 1].coins, 0.0);
  const auto& c2 = e.obs[bonus_steps[1]];
  EXPECT_NEAR(e.steps[bonus_steps[1]].reward, 10.0, 1.0);
  EXPECT_LT((Eigen::Vector2d(c2.x, c2.y) - Eigen::Vector2d(3.0, kCoin2Y)).norm(), 1.0);
  EXPECT_EQ(c2.coins, 2.0);
  EXPECT_EQ(bonus_steps[2], e.steps.size() - 1);
  EXPECT_NEAR(e.last().reward, 20.0, 1.0);
  EXPECT_EQ(e.obs.back().coins, 2.0);
}

TEST(GatherFamily, TheGoalWithoutTheCoinsIsNoSuccess) {
  auto env = test::makeEnv("point", "gather");
  env->reset({-4.0, 4.0}, 2);  // coins off the straight line x = 0
  Waypoints w{{{0.0, kGoalY}}};
  auto e = test::runEpisode(*env, std::ref(w));
  EXPECT_FALSE(e.last().success);
  EXPECT_EQ(e.last().reason, "timeout");
  EXPECT_EQ(static_cast<int>(e.steps.size()), env->horizon());
  EXPECT_EQ(e.obs.back().coins, 0.0);
  EXPECT_LT(std::abs(e.obs.back().y - kGoalY), 0.3) << "the robot did reach the goal";
  for (const auto& s : e.steps) EXPECT_LT(s.reward, 5.0);
}

TEST(GatherFamily, OneCoinVariantHidesOnlyTheFirstCoin) {
  auto env = test::makeEnv("point", "gather_one_coin");
  ASSERT_EQ(env->family().paramSpec().dim(), 1);
  EXPECT_EQ(env->family().paramSpec().names[0], "coin1_x");
  EXPECT_EQ(env->family().paramSpec().lower[0], -4.5);
  EXPECT_EQ(env->family().paramSpec().upper[0], 4.5);
  env->reset({2.5}, 3);
  Waypoints w{{{2.5, kCoin1Y}, {0.0, kCoin2Y}, {0.0, kGoalY}}};  // coin 2 fixed at x = 0
  auto e = test::runEpisode(*env, std::ref(w));
  ASSERT_TRUE(e.last().success) << e.last().reason;
  EXPECT_EQ(e.obs.back().coins, 2.0);
  EXPECT_NEAR(e.total, 10.0 + 10.0 + 20.0 + 16.0, 2.5);  // bonuses + about 16 m of progress
}

TEST(GatherFamily, TwoHiddenCoinsInRange) {
  auto env = test::makeEnv("point", "gather");
  const auto& spec = env->family().paramSpec();
  ASSERT_EQ(spec.dim(), 2);
  EXPECT_EQ(spec.names, (std::vector<std::string>{"coin1_x", "coin2_x"}));
  try {
    env->reset({0.0, 5.0}, 1);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("coin2_x"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[-4.5, 4.5]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace mlps_sim
