// Collision culling on the scene it exists for: the Ant on the paper's 10b-3c course.
#include <gtest/gtest.h>

#include <cmath>

#include "mlps_sim/env.h"
#include "test_helpers.h"

namespace mlps_sim {
namespace {

constexpr const char* kCourse10b3c =
    "{families: [goal, bridge, gather_one_coin], n_barriers: 10, seed: 0, reward: sparse}";

struct Rollout {
  std::vector<std::vector<double>> qpos;
  std::vector<int> ncon;
};

// A walking-like open-loop gait for `steps` control steps from the same reset.
Rollout walk(Env& env, int steps) {
  Rollout r;
  env.resetSampled(3);
  std::vector<double> a(env.actionDim());
  for (int t = 0; t < steps && !env.done(); ++t) {
    for (int i = 0; i < env.actionDim(); ++i) a[i] = std::sin(0.3 * t + 1.7 * i);
    env.step(a);
    const mjData* d = env.data();
    r.qpos.emplace_back(d->qpos, d->qpos + env.model()->nq);
    r.ncon.push_back(d->ncon);
  }
  return r;
}

TEST(CollisionCulling, LeavesMostOfTheCourseOutOfTheAntsCollisionTests) {
  auto env = test::makeEnv("ant", "course", kCourse10b3c);
  env->resetSampled(3);
  const CollisionCulling& c = env->collisionCulling();
  ASSERT_GT(c.staticGeoms(), 20);
  // The start pad, the back wall and the first barrier's floor at most.
  EXPECT_LE(c.activeStaticGeoms(), 4);
  EXPECT_GE(c.activeStaticGeoms(), 1);  // the floor it stands on
}

TEST(CollisionCulling, TheAntWalksTheSameCourseToTheLastBit) {
  auto culled = test::makeEnv("ant", "course", kCourse10b3c);
  auto full = test::makeEnv("ant", "course", kCourse10b3c);
  full->setCollisionCullingMargin(0.0);
  Rollout a = walk(*culled, 400), b = walk(*full, 400);
  ASSERT_EQ(a.qpos.size(), b.qpos.size());
  EXPECT_EQ(a.qpos, b.qpos);
  EXPECT_EQ(a.ncon, b.ncon);
  int touching = 0;
  for (int n : a.ncon) touching += n > 0;
  EXPECT_GT(touching, static_cast<int>(a.ncon.size()) / 2);  // the comparison saw contacts
  EXPECT_EQ(culled->collisionCulling().overruns(), 0);
}

TEST(CollisionCulling, NeverCullsAPlane) {
  auto env = test::makeEnv("ant", "forward");
  env->resetSampled(1);
  EXPECT_EQ(env->collisionCulling().staticGeoms(), 0);  // the floor is a plane: always tested
}

TEST(CollisionCulling, ItsStateNeedsAReset) {
  auto env = test::makeEnv("ant", "forward");
  EXPECT_THROW(env->collisionCulling(), std::logic_error);
}

}  // namespace
}  // namespace mlps_sim
