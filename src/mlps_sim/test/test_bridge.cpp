#include <gtest/gtest.h>

#include <cmath>

#include "corridor_test_helpers.h"
#include "mlps_sim/families/bridge.h"

namespace mlps_sim {
namespace {

using test::CorridorObs;

// Defaults (config/families/bridge.yaml): chasm over midlane +- 4, bridge width 3 at x = 0,
// drift 0.5 m/s per unit of wind, goal at 16 past the midlane.
constexpr double kChasmHalf = 4.0, kBridgeHalf = 1.5, kDriftScale = 0.5;

std::vector<double> straight(const CorridorObs&) { return {0.0, 1.0}; }
std::vector<double> counterSteer(const CorridorObs& o) {
  return {std::clamp(-4.0 * o.x, -1.0, 1.0), 1.0};
}

TEST(BridgeFamily, WindDriftsSidewaysWithTheSignAndSpeedOfItsParameter) {
  auto env = test::makeEnv("point", "bridge");
  for (double wind : {-2.0, 2.0}) {
    SCOPED_TRACE("wind " + std::to_string(wind));
    env->reset({wind}, 1);
    const double dt = env->controlDt();
    auto e = test::runEpisode(*env, straight, 60);
    int in_wind = 0, before = 0;
    for (size_t t = 1; t < e.obs.size(); ++t) {
      const double dx = e.obs[t].x - e.obs[t - 1].x;
      if (std::abs(e.obs[t - 1].y) < kChasmHalf - 0.5 && std::abs(e.obs[t].y) < kChasmHalf - 0.5) {
        // No x force acts on the point, so all sideways motion is the wind's drift.
        EXPECT_NEAR(dx, wind * kDriftScale * dt, 1e-3) << "step " << t;
        ++in_wind;
      } else if (e.obs[t].y < -kChasmHalf - 0.5) {
        EXPECT_NEAR(dx, 0.0, 1e-6) << "wind before the chasm, step " << t;
        ++before;
      }
    }
    EXPECT_GT(in_wind, 5);
    EXPECT_GT(before, 5);
  }
}

TEST(BridgeFamily, StraightAheadIsBlownOffAtFullWind) {
  auto env = test::makeEnv("point", "bridge");
  for (double wind : {-3.0, 3.0}) {
    SCOPED_TRACE("wind " + std::to_string(wind));
    env->reset({wind}, 2);
    auto e = test::runEpisode(*env, straight);
    EXPECT_FALSE(e.last().success);
    EXPECT_EQ(e.last().reason, "fell");
    EXPECT_GT(e.obs.back().x * wind, kBridgeHalf) << "fell off the side the wind blows to";
    EXPECT_LT(env->robot().basePosition(env->data()).z(), -0.3);
  }
}

TEST(BridgeFamily, CounterSteeringCrossesAtEveryWindInTheRange) {
  auto env = test::makeEnv("point", "bridge");
  for (double wind = -3.0; wind <= 3.0; wind += 1.0) {
    SCOPED_TRACE("wind " + std::to_string(wind));
    env->reset({wind}, 3);
    auto e = test::runEpisode(*env, counterSteer);
    ASSERT_TRUE(e.last().success) << e.last().reason;
    EXPECT_EQ(e.last().reason, "success");
    EXPECT_GT(e.last().reward, 20.0);  // the goal bonus on the last step
    for (const auto& o : e.obs) EXPECT_LT(std::abs(o.x), kBridgeHalf);
    // Progress telescopes to (start-to-goal distance - goal radius), about 25, plus the bonus.
    EXPECT_NEAR(e.total, 25.0 + 20.0, 1.0);
  }
}

TEST(BridgeFamily, FallingIntoTheChasmEndsTheEpisode) {
  auto env = test::makeEnv("point", "bridge");
  env->reset({0.0}, 4);
  // Walk to the chasm beside the bridge.
  auto e = test::runEpisode(*env, [](const CorridorObs& o) {
    return test::towards({o.x, o.y}, {6.0, 0.0}, 2.0);
  });
  EXPECT_EQ(e.last().reason, "fell");
  EXPECT_FALSE(e.last().success);
  EXPECT_LT(e.obs.back().y, kChasmHalf);
}

TEST(BridgeFamily, RejectsOutOfRangeWindAndBadGeometry) {
  auto env = test::makeEnv("point", "bridge");
  try {
    env->reset({3.5}, 1);
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("wind"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("[-3, 3]"), std::string::npos) << e.what();
  }
  try {
    test::makeEnv("point", "bridge", "{bridge_width: 30}");
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("family.bridge_width"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("30"), std::string::npos) << e.what();
  }
  EXPECT_THROW(test::makeEnv("point", "bridge", "{wind: 1}"), ConfigError);  // unknown key
}

}  // namespace
}  // namespace mlps_sim
