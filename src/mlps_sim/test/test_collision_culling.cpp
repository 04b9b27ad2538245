// Collision culling on the scene it exists for: the Ant on the paper's 10b-3c course.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>

#include "mlps_sim/env.h"
#include "mlps_sim/mujoco_handles.h"
#include "test_helpers.h"

namespace mlps_sim {
namespace {

constexpr const char* kCourse10b3c =
    "{families: [goal, bridge, gather_one_coin], n_barriers: 10, seed: 0, reward: sparse}";

struct Rollout {
  std::vector<std::vector<double>> qpos;
  std::vector<int> ncon;
};

// A walking-like open-loop gait for `steps` control steps, from a new reset whenever the ant
// falls or flips.
Rollout walk(Env& env, int steps) {
  Rollout r;
  std::uint64_t seed = 3;
  env.resetSampled(seed);
  std::vector<double> a(env.actionDim());
  for (int t = 0; t < steps; ++t) {
    if (env.done()) env.resetSampled(++seed);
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
  // The floor it stands on: a box, or the floor plane in their place.
  EXPECT_GE(c.activeStaticGeoms() + c.floorPlaneActive(), 1);
}

TEST(CollisionCulling, TheAntWalksTheSameCourseToTheLastBit) {
  for (const char* robot : {"{}", "{floor_plane: false}", "{merge_static_boxes: false}"}) {
    SCOPED_TRACE(robot);
    auto make = [&] {
      return mlps_sim::makeEnv("ant", ConfigReader::fromString(robot, "robot"), "course",
                               ConfigReader::fromString(kCourse10b3c, "family"));
    };
    auto culled = make(), full = make();
    full->setCollisionCullingMargin(0.0);
    Rollout a = walk(*culled, 400), b = walk(*full, 400);
    ASSERT_EQ(a.qpos.size(), b.qpos.size());
    EXPECT_EQ(a.qpos, b.qpos);
    EXPECT_EQ(a.ncon, b.ncon);
    int touching = 0;
    for (int n : a.ncon) touching += n > 0;
    EXPECT_GT(touching, static_cast<int>(a.ncon.size()) / 10);  // the comparison saw contacts
    EXPECT_EQ(culled->collisionCulling().overruns(), 0);
  }
}

TEST(FloorPlane, CarriesTheAntOverMostOfTheCourse) {
  auto env = test::makeEnv("ant", "course", kCourse10b3c);
  walk(*env, 400);
  const CollisionCulling& c = env->collisionCulling();
  EXPECT_GE(c.floorBoxes(), 6);  // 9 once abutting ones are merged (merged_boxes.h), 19 before
  EXPECT_GT(c.floorPlaneSteps(), 300);
}

// Where a capsule (an Ant leg) touches the floor by at most 1 cm, the plane's contacts are the box
// top's: the same points and depths, up to their order. The normal points the other way (MuJoCo
// orders a pair by geom type: plane-capsule, capsule-box), so the contact frame's tangents, and
// with them the pyramidal friction cone's edges, differ: the dynamics are not the boxes' to the
// bit (docs/experiments/ant_tier.md).
TEST(FloorPlane, ShallowContactsAreTheBoxTopsContacts) {
  const std::string body =
      "<body><freejoint/><geom type=\"capsule\" size=\"0.08\" fromto=\"0 0 0 0.4 0.4 0\" "
      "margin=\"0.01\"/></body></worldbody></mujoco>";
  ModelPtr box = loadModelFromString(
      "<mujoco><worldbody><geom type=\"box\" size=\"5 5 0.25\" pos=\"0 0 -0.25\"/>" + body);
  ModelPtr plane =
      loadModelFromString("<mujoco><worldbody><geom type=\"plane\" size=\"0 0 1\"/>" + body);
  DataPtr db = makeData(box.get()), dp = makeData(plane.get());
  Rng rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int compared = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    double q[7] = {u(rng), u(rng), 0.07 + 0.2 * std::abs(u(rng)), u(rng), u(rng), u(rng), u(rng)};
    const double norm = std::sqrt(q[3] * q[3] + q[4] * q[4] + q[5] * q[5] + q[6] * q[6]);
    for (int i = 3; i < 7; ++i) q[i] /= norm;
    for (auto [m, d] : {std::pair{box.get(), db.get()}, std::pair{plane.get(), dp.get()}}) {
      std::copy(q, q + 7, d->qpos);
      mj_kinematics(m, d);
      mj_collision(m, d);
    }
    bool shallow = db->ncon + dp->ncon > 0;
    for (const mjData* d : {db.get(), dp.get()}) {
      for (int i = 0; i < d->ncon; ++i) shallow = shallow && d->contact[i].dist > -0.01;
    }
    if (!shallow) continue;
    ++compared;
    ASSERT_EQ(db->ncon, dp->ncon) << "trial " << trial;
    for (int i = 0; i < dp->ncon; ++i) {
      bool found = false;
      for (int j = 0; j < db->ncon && !found; ++j) {
        const mjContact &p = dp->contact[i], &b = db->contact[j];
        found = std::abs(p.dist - b.dist) < 1e-9 && std::abs(p.frame[2] + b.frame[2]) < 1e-9;
        for (int k = 0; k < 3; ++k) found = found && std::abs(p.pos[k] - b.pos[k]) < 1e-9;
      }
      EXPECT_TRUE(found) << "trial " << trial << ": plane contact " << i << " not among the box's";
    }
  }
  EXPECT_GT(compared, 200);
}

Eigen::AlignedBox2d rect(double x0, double y0, double x1, double y1) {
  return Eigen::AlignedBox2d(Eigen::Vector2d(x0, y0), Eigen::Vector2d(x1, y1));
}

TEST(IsCovered, TilesThatMeetAlongAnEdgeCoverAcrossTheSeam) {
  const std::vector<Eigen::AlignedBox2d> floor{rect(0, 0, 2, 4), rect(2, 0, 5, 4)};
  EXPECT_TRUE(isCovered(rect(1, 1, 3, 3), floor));
  EXPECT_TRUE(isCovered(rect(0, 0, 5, 4), floor));
  EXPECT_FALSE(isCovered(rect(1, 1, 3, 4.5), floor));  // past the far edge
  EXPECT_FALSE(isCovered(rect(-0.1, 1, 1, 2), floor));
  EXPECT_FALSE(isCovered(rect(1, 1, 3, 3), {}));
}

TEST(IsCovered, AGapBetweenTilesIsNotCovered) {
  const std::vector<Eigen::AlignedBox2d> floor{rect(0, 0, 4, 2), rect(0, 3, 4, 5)};
  EXPECT_FALSE(isCovered(rect(1, 1, 2, 4), floor));  // spans the gap 2 < y < 3
  EXPECT_TRUE(isCovered(rect(1, 3.5, 2, 4.5), floor));
  // An L of three tiles leaves a corner hole.
  const std::vector<Eigen::AlignedBox2d> l{rect(0, 0, 1, 1), rect(1, 0, 2, 1), rect(0, 1, 1, 2)};
  EXPECT_FALSE(isCovered(rect(0.5, 0.5, 1.5, 1.5), l));
  EXPECT_TRUE(isCovered(rect(0.5, 0.2, 1.5, 0.8), l));
}

// Two floor boxes (top at z = 0) with a 2 m gap between them, a wall standing on the first, the
// floor plane, and a free sphere.
constexpr const char* kGapScene = R"(<mujoco>
  <worldbody>
    <geom name="near" type="box" size="5 5 0.25" pos="0 0 -0.25"/>
    <geom name="far" type="box" size="5 5 0.25" pos="0 12 -0.25"/>
    <geom name="wall" type="box" size="0.1 5 0.5" pos="-5.1 0 0.5"/>
    <geom name="floor_plane" type="plane" size="0 0 1"/>
    <body name="ball" pos="0 0 0.3"><freejoint/><geom type="sphere" size="0.2"/></body>
  </worldbody>
</mujoco>)";

struct GapScene {
  ModelPtr model = loadModelFromString(kGapScene);
  DataPtr data = makeData(model.get());
  CollisionCulling culling;
  GapScene() {
    mj_kinematics(model.get(), data.get());
    culling.bind(model.get(), data.get());
  }
  // Puts the ball at (x, y, z) at rest and lets the culling decide.
  void place(double x, double y, double z) {
    mj_resetData(model.get(), data.get());
    data->qpos[0] = x, data->qpos[1] = y, data->qpos[2] = z;
    culling.restoreAll(model.get());
    mj_forward(model.get(), data.get());
    culling.restart(model.get(), data.get(), CollisionCulling::kDefaultMargin);
  }
  bool collides(const char* geom) const {
    const int g = mj_name2id(model.get(), mjOBJ_GEOM, geom);
    return model->geom_contype[g] || model->geom_conaffinity[g];
  }
};

TEST(FloorPlane, StandsInForTheFloorBoxesOverSolidGround) {
  GapScene s;
  EXPECT_EQ(s.culling.floorBoxes(), 2);
  s.place(0, 0, 0.3);
  EXPECT_TRUE(s.culling.floorPlaneActive());
  EXPECT_TRUE(s.collides("floor_plane"));
  EXPECT_FALSE(s.collides("near"));
  EXPECT_FALSE(s.collides("far"));
  // Next to the wall standing on the floor: still solid ground under every reach.
  s.place(-4.4, 0, 0.3);
  EXPECT_TRUE(s.culling.floorPlaneActive());
  EXPECT_TRUE(s.collides("wall"));
}

TEST(FloorPlane, GivesWayToTheBoxesNearAGapOrBelowTheFloor) {
  GapScene s;
  s.place(0, 4.5, 0.3);  // its reach hangs over the gap (5 < y < 7)
  EXPECT_FALSE(s.culling.floorPlaneActive());
  EXPECT_FALSE(s.collides("floor_plane"));
  EXPECT_TRUE(s.collides("near"));
  s.place(0, 6, -1.0);  // fallen into the gap
  EXPECT_FALSE(s.culling.floorPlaneActive());
  s.culling.restoreAll(s.model.get());
  EXPECT_FALSE(s.collides("floor_plane"));  // never on outside update()
}

TEST(FloorPlane, TheBallRestsAndFallsAsOnTheBoxes) {
  // Dropped over solid floor it settles on the plane at the boxes' height; rolled toward the gap
  // it drops into it (the boxes' edge is back by then).
  GapScene s;
  s.place(0, 0, 0.5);
  for (int t = 0; t < 500; ++t) {
    s.culling.update(s.model.get(), s.data.get());
    mj_step(s.model.get(), s.data.get());
  }
  EXPECT_NEAR(s.data->qpos[2], 0.2, 2e-3);
  EXPECT_GT(s.culling.floorPlaneSteps(), 400);
  s.place(0, 3, 0.21);
  s.data->qvel[1] = 3.0;  // 3 m/s toward the gap
  for (int t = 0; t < 1000; ++t) {
    s.culling.update(s.model.get(), s.data.get());
    mj_step(s.model.get(), s.data.get());
  }
  EXPECT_LT(s.data->qpos[2], -1.0);
  EXPECT_EQ(s.culling.overruns(), 0);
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
