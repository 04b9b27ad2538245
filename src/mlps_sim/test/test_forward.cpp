#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mlps_sim/env.h"
#include "test_helpers.h"

namespace mlps_sim {
namespace {

// The forward family's reward is gym Ant-v4's without contact forces: x velocity + healthy
// bonus - 0.5 |ctrl|^2 per control step. Checked term by term against the simulator's state.
TEST(ForwardFamily, RewardIsForwardVelocityPlusHealthyMinusControlCost) {
  auto env = test::makeEnv("ant", "forward");
  EXPECT_EQ(env->family().paramSpec().dim(), 0);
  env->reset({}, 7);
  EXPECT_EQ(env->layout().size(), 27);  // qpos[2:] (13) + qvel (14), as gym's Ant
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);  // beyond +-1: the robot clips
  for (int t = 0; t < 200 && !env->done(); ++t) {
    const double x0 = env->robot().basePosition(env->data()).x();
    std::vector<double> a(8);
    for (double& v : a) v = u(rng);
    const StepResult r = env->step(a);
    const double x1 = env->robot().basePosition(env->data()).x();
    double ctrl_sq = 0.0;
    for (double v : a) ctrl_sq += std::pow(std::clamp(v, -1.0, 1.0), 2);
    EXPECT_NEAR(r.reward, (x1 - x0) / env->controlDt() + 1.0 - 0.5 * ctrl_sq, 1e-9) << "step " << t;
  }
}

TEST(ForwardFamily, ConfigScalesEachTermAndRejectsUnknownKeys) {
  auto env = test::makeEnv("ant", "forward",
                           "{forward_weight: 0, healthy_reward: 2.5, ctrl_cost_weight: 0}");
  env->reset({}, 1);
  std::vector<double> a(8, 0.7);
  EXPECT_DOUBLE_EQ(env->step(a).reward, 2.5);
  EXPECT_THROW(test::makeEnv("ant", "forward", "{horizon_: 10}"), ConfigError);
}

TEST(ForwardFamily, EpisodeEndsAtTheHorizonOrWhenTheAntFalls) {
  auto env = test::makeEnv("ant", "forward", "{horizon: 50}");
  env->reset({}, 2);
  std::vector<double> zero(8, 0.0);
  StepResult r;
  int steps = 0;
  while (!env->done()) {
    r = env->step(zero);
    ++steps;
  }
  EXPECT_EQ(steps, 50);  // standing still is healthy
  EXPECT_FALSE(r.success);
}

}  // namespace
}  // namespace mlps_sim
