// Sweeps over the registries: every robot under every task family resets and steps, and the same
// seeds reproduce the same episode exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "mlps_sim/env.h"
#include "test_helpers.h"

namespace mlps_sim {
namespace {

struct Trace {
  std::vector<std::vector<double>> obs;
  std::vector<double> rewards;
  std::vector<std::string> reasons;
  TaskParams params;
};

// Resets from `seed` and steps with seeded uniform actions, resetting after done.
Trace runSeeded(Env& env, std::uint64_t seed, int steps) {
  Trace tr;
  env.resetSampled(seed);
  tr.params = env.params();
  tr.obs.push_back(env.observation());
  Rng rng(seed + 100);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> a(env.actionDim());
  for (int t = 0; t < steps; ++t) {
    if (env.done()) env.resetSampled(seed + 1000 + t);
    for (auto& x : a) x = u(rng);
    StepResult r = env.step(a);
    tr.obs.push_back(env.observation());
    tr.rewards.push_back(r.reward);
    tr.reasons.push_back(r.reason);
  }
  return tr;
}

TEST(Registries, HaveTheObstacleCourseEntries) {
  auto robots = robotRegistry().names();
  auto families = taskFamilyRegistry().names();
  for (const char* r : {"ant", "point"})
    EXPECT_NE(std::find(robots.begin(), robots.end(), r), robots.end()) << r;
  for (const char* f :
       {"goal", "bridge", "gather", "gather_one_coin", "box", "course", "goal_smooth"})
    EXPECT_NE(std::find(families.begin(), families.end(), f), families.end()) << f;
}

TEST(Registries, EveryRobotUnderEveryFamilyResetsAndSteps) {
  for (const auto& robot : robotRegistry().names()) {
    for (const auto& family : taskFamilyRegistry().names()) {
      SCOPED_TRACE(robot + " x " + family);
      std::unique_ptr<Env> env;
      ASSERT_NO_THROW(env = test::makeEnv(robot, family));
      ASSERT_GT(env->horizon(), 0);
      Trace tr;
      ASSERT_NO_THROW(tr = runSeeded(*env, 1, 20));
      EXPECT_EQ(static_cast<int>(tr.obs[0].size()), env->layout().size());
      EXPECT_EQ(static_cast<int>(tr.params.size()), env->family().paramSpec().dim());
      EXPECT_NO_THROW(env->family().validate(tr.params));
      for (const auto& o : tr.obs) {
        ASSERT_EQ(o.size(), tr.obs[0].size());
        for (double v : o) ASSERT_TRUE(std::isfinite(v));
      }
      for (double r : tr.rewards) EXPECT_TRUE(std::isfinite(r));
      for (const auto& why : tr.reasons) EXPECT_NE(why, "unstable");
    }
  }
}

// The collision culling (collision_culling.h) is an optimisation only: with it and without it,
// every robot under every family produces the same episode to the last bit.
TEST(Registries, CollisionCullingLeavesEveryEpisodeBitIdentical) {
  for (const auto& robot : robotRegistry().names()) {
    for (const auto& family : taskFamilyRegistry().names()) {
      SCOPED_TRACE(robot + " x " + family);
      auto culled = test::makeEnv(robot, family);
      auto full = test::makeEnv(robot, family);
      full->setCollisionCullingMargin(0.0);
      Trace a = runSeeded(*culled, 11, 60);
      Trace b = runSeeded(*full, 11, 60);
      EXPECT_EQ(a.obs, b.obs);
      EXPECT_EQ(a.rewards, b.rewards);
      EXPECT_EQ(a.reasons, b.reasons);
      EXPECT_EQ(culled->collisionCulling().overruns(), 0);
      // Unculled, every static geom collides but the floor boxes the floor plane stands in for.
      const CollisionCulling& c = full->collisionCulling();
      EXPECT_EQ(c.activeStaticGeoms() + (c.floorPlaneActive() ? c.floorBoxes() : 0),
                c.staticGeoms());
    }
  }
}

TEST(Registries, TheSameSeedReproducesTheSameEpisode) {
  for (const auto& robot : robotRegistry().names()) {
    for (const auto& family : taskFamilyRegistry().names()) {
      SCOPED_TRACE(robot + " x " + family);
      auto a = test::makeEnv(robot, family);
      auto b = test::makeEnv(robot, family);
      Trace ta = runSeeded(*a, 7, 30);
      Trace tb = runSeeded(*b, 7, 30);
      EXPECT_EQ(ta.params, tb.params);
      EXPECT_EQ(ta.obs, tb.obs);  // exactly: same floats
      EXPECT_EQ(ta.rewards, tb.rewards);
      EXPECT_EQ(ta.reasons, tb.reasons);
      // And again on the same env (a cached model must not carry state over).
      Trace tc = runSeeded(*a, 7, 30);
      EXPECT_EQ(ta.obs, tc.obs);
    }
  }
}

TEST(Registries, DifferentSeedsGiveDifferentStarts) {
  for (const std::string robot : {"ant", "point"}) {
    for (const std::string family :
         {"goal", "bridge", "gather", "gather_one_coin", "box", "course", "goal_smooth"}) {
      SCOPED_TRACE(robot + " x " + family);
      auto env = test::makeEnv(robot, family);
      Trace t1 = runSeeded(*env, 1, 0);
      Trace t2 = runSeeded(*env, 2, 0);
      EXPECT_NE(t1.obs[0], t2.obs[0]) << "reset noise or task sampling must depend on the seed";
    }
  }
}

// Training tasks drawn by mlps.task_sampling: stratified rely on this: every family's tasks are
// valid, and each parameter's n strata hold exactly one task each.
TEST(Registries, LatinHypercubeTasksFillEveryStratumOnce) {
  for (const auto& family : taskFamilyRegistry().names()) {
    SCOPED_TRACE(family);
    auto env = test::makeEnv("point", family);
    const ParamSpec& spec = env->family().paramSpec();
    for (int n : {1, 7, 16}) {
      Rng rng(3);
      const auto tasks = sampleLatinHypercube(env->family(), n, rng);
      ASSERT_EQ(static_cast<int>(tasks.size()), n);
      for (const auto& t : tasks) EXPECT_NO_THROW(env->family().validate(t));
      for (int d = 0; d < spec.dim(); ++d) {
        std::vector<int> hits(n, 0);
        const double width = (spec.upper[d] - spec.lower[d]) / n;
        for (const auto& t : tasks)
          ++hits[std::min(n - 1, static_cast<int>((t[d] - spec.lower[d]) / width))];
        EXPECT_EQ(hits, std::vector<int>(n, 1)) << spec.names[d] << ", n = " << n;
      }
      Rng again(3);
      EXPECT_EQ(sampleLatinHypercube(env->family(), n, again), tasks);
    }
  }
}

}  // namespace
}  // namespace mlps_sim
