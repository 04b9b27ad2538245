#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "mlps_sim/env.h"
#include "mlps_sim/families/corridor.h"
#include "mlps_sim/mujoco_handles.h"
#include "mlps_sim/robots/ant.h"
#include "mlps_sim/robots/point.h"
#include "test_helpers.h"

namespace mlps_sim {
namespace {

// A test task with an optional floor that can tamper with the state before one step, to drive
// the robot into states a controller cannot reach reliably.
class ProbeTask : public Task {
 public:
  ProbeTask(bool floor, int at_step, std::function<void(const mjModel*, mjData*)> tamper)
      : floor_(floor), at_step_(at_step), tamper_(std::move(tamper)) {}
  void buildScene(Scene& s) const override {
    if (floor_) s.add(corridor::floorBox("floor", -5, 5, -5, 5));
  }
  ObsLayout observationLayout(const Robot& r) const override {
    ObsLayout l;
    l.add("proprio", r.proprioDim());
    return l;
  }
  Eigen::Vector3d robotStart() const override { return {0, 0, 0}; }
  void reset(World&, Rng&) override { step_ = 0; }
  void beforeStep(World& w) override {
    if (step_++ == at_step_ && tamper_) tamper_(w.model, w.data);
  }
  TaskStep afterStep(World&) override { return {}; }
  void observe(const World& w, double* out) const override { w.robot.proprio(w.data, out); }

 private:
  bool floor_;
  int at_step_;
  std::function<void(const mjModel*, mjData*)> tamper_;
  int step_ = 0;
};

class ProbeFamily : public TaskFamily {
 public:
  ProbeFamily(bool floor, int at_step = -1,
              std::function<void(const mjModel*, mjData*)> tamper = {})
      : floor_(floor), at_step_(at_step), tamper_(std::move(tamper)) {}
  std::string name() const override { return "probe"; }
  const ParamSpec& paramSpec() const override { return spec_; }
  int horizon() const override { return 1000; }
  std::unique_ptr<Task> makeTask(const TaskParams&) const override {
    return std::make_unique<ProbeTask>(floor_, at_step_, tamper_);
  }

 private:
  bool floor_;
  int at_step_;
  std::function<void(const mjModel*, mjData*)> tamper_;
  ParamSpec spec_;
};

Env probeEnv(std::unique_ptr<Robot> robot, bool floor, int at_step = -1,
             std::function<void(const mjModel*, mjData*)> tamper = {}) {
  return Env(std::move(robot), std::make_unique<ProbeFamily>(floor, at_step, std::move(tamper)));
}

double torsoZ(const Env& env) { return env.robot().basePosition(env.data()).z(); }

TEST(AntRobot, ModelMatchesTheGymAnt) {
  auto env = test::makeEnv("ant", "goal");
  env->reset({0.0}, 1);
  const mjModel* m = env->model();
  EXPECT_EQ(m->nu, 8);
  EXPECT_EQ(env->actionDim(), 8);
  EXPECT_EQ(m->opt.integrator, mjINT_RK4);
  EXPECT_DOUBLE_EQ(m->opt.timestep, 0.01);
  EXPECT_DOUBLE_EQ(env->controlDt(), 0.05);
  EXPECT_EQ(env->robot().proprioDim(), 27);  // qpos[2:] + qvel
  EXPECT_EQ(env->layout().entry("proprio").size, 27);
  const double deg = M_PI / 180.0;
  auto range = [&](const char* name, double lo, double hi) {
    const int j = requireId(m, mjOBJ_JOINT, name);
    EXPECT_EQ(m->jnt_type[j], mjJNT_HINGE) << name;
    EXPECT_NEAR(m->jnt_range[2 * j], lo * deg, 1e-9) << name;
    EXPECT_NEAR(m->jnt_range[2 * j + 1], hi * deg, 1e-9) << name;
    EXPECT_DOUBLE_EQ(m->dof_armature[m->jnt_dofadr[j]], 1.0) << name;
    EXPECT_DOUBLE_EQ(m->dof_damping[m->jnt_dofadr[j]], 1.0) << name;
  };
  for (const char* hip : {"ant_fl_hip", "ant_fr_hip", "ant_bl_hip", "ant_br_hip"})
    range(hip, -30, 30);
  range("ant_fl_ankle", 30, 70);
  range("ant_br_ankle", 30, 70);
  range("ant_fr_ankle", -70, -30);
  range("ant_bl_ankle", -70, -30);
  for (int a = 0; a < m->nu; ++a) {
    EXPECT_DOUBLE_EQ(m->actuator_gear[6 * a], 150.0);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a], -1.0);
    EXPECT_DOUBLE_EQ(m->actuator_ctrlrange[2 * a + 1], 1.0);
  }
  const int torso = requireId(m, mjOBJ_GEOM, "ant_torso_geom");
  EXPECT_EQ(m->geom_type[torso], mjGEOM_SPHERE);
  EXPECT_DOUBLE_EQ(m->geom_size[3 * torso], 0.25);
  // The scene's floor keeps MuJoCo's default contact filter, so the ant stands on it: the box,
  // or the floor plane standing in for it where the floor is solid (collision_culling.h).
  // The start pad, with the abutting barrier floor merged into it (merged_boxes.h).
  const int floor = requireId(m, mjOBJ_GEOM, "start_pad");
  const int plane = requireId(m, mjOBJ_GEOM, CollisionCulling::kFloorPlaneGeom);
  EXPECT_EQ(std::max(m->geom_conaffinity[floor], m->geom_conaffinity[plane]), 1);
}

TEST(AntRobot, ResetPlacesTheTorsoAboveTheFloorWithNoise) {
  auto env = test::makeEnv("ant", "goal");
  env->reset({0.0}, 1);
  std::vector<double> q1(env->data()->qpos, env->data()->qpos + 15);
  std::vector<double> v1(env->data()->qvel, env->data()->qvel + 14);
  EXPECT_NEAR(q1[0], 0.0, 0.1);
  EXPECT_NEAR(q1[1], 0.0, 0.1);
  EXPECT_NEAR(q1[2], 0.75, 0.1);
  double v2sum = 0;
  for (double v : v1) v2sum += v * v;
  EXPECT_GT(std::sqrt(v2sum / 14), 0.02);  // 0.1 N(0, 1) noise
  EXPECT_LT(std::sqrt(v2sum / 14), 0.5);
  env->reset({0.0}, 1);
  EXPECT_EQ(std::vector<double>(env->data()->qpos, env->data()->qpos + 15), q1);
  env->reset({0.0}, 2);
  EXPECT_NE(std::vector<double>(env->data()->qpos, env->data()->qpos + 15), q1);
}

TEST(AntRobot, AtRestItStandsHealthyOnTheFloor) {
  auto env = test::makeEnv("ant", "goal");
  env->reset({0.0}, 3);
  for (int t = 0; t < 100; ++t) {
    auto r = env->step(std::vector<double>(8, 0.0));
    ASSERT_FALSE(r.done) << "step " << t << ": " << r.reason;
    EXPECT_GT(torsoZ(*env), 0.25) << "step " << t;
    EXPECT_LT(torsoZ(*env), 1.0) << "step " << t;
  }
}

TEST(AntRobot, FallingBelowTheHealthyRangeEndsTheEpisode) {
  Env env = probeEnv(std::make_unique<AntRobot>(), /*floor=*/false);
  env.reset({}, 1);
  double prev_z = torsoZ(env);
  StepResult r;
  int t = 0;
  for (; t < 100 && !r.done; ++t) {
    prev_z = torsoZ(env);
    r = env.step(std::vector<double>(8, 0.0));
  }
  ASSERT_TRUE(r.done);
  EXPECT_EQ(r.reason, "unhealthy");
  EXPECT_FALSE(r.success);
  EXPECT_FALSE(r.truncated);
  EXPECT_GE(prev_z, 0.2);
  EXPECT_LT(torsoZ(env), 0.2);
  EXPECT_THROW(env.step(std::vector<double>(8, 0.0)), std::logic_error);
}

TEST(AntRobot, TorsoAboveTheHealthyRangeEndsTheEpisode) {
  Env env = probeEnv(std::make_unique<AntRobot>(), true, 3,
                     [](const mjModel*, mjData* d) { d->qpos[2] = 1.5; });
  env.reset({}, 1);
  for (int t = 0; t < 3; ++t) ASSERT_FALSE(env.step(std::vector<double>(8, 0.0)).done) << t;
  auto r = env.step(std::vector<double>(8, 0.0));
  EXPECT_TRUE(r.done);
  EXPECT_EQ(r.reason, "unhealthy");
}

TEST(AntRobot, HealthyRangeIsConfigurable) {
  auto robot = AntRobot::create(ConfigReader::fromString("{healthy_z_max: 2.0}", "robot"));
  Env env =
      probeEnv(std::move(robot), true, 0, [](const mjModel*, mjData* d) { d->qpos[2] = 1.5; });
  env.reset({}, 1);
  EXPECT_FALSE(env.step(std::vector<double>(8, 0.0)).done);
  EXPECT_THROW(AntRobot::create(ConfigReader::fromString("{healthy_z_min: 1.5}", "robot")),
               ConfigError);
}

// Env-level: a non-finite or exploding state ends the episode as "unstable", for every robot,
// and the observation keeps its last finite value.
TEST(EnvStability, NonFiniteOrExplodingStateEndsUnstable) {
  for (const std::string robot : {"ant", "point"}) {
    for (double bad : {std::nan(""), 1e12}) {
      SCOPED_TRACE(robot + " qvel = " + std::to_string(bad));
      auto make = [&] { return robotRegistry().create(robot, ConfigReader::fromString("{}")); };
      Env env = probeEnv(make(), true, 2, [bad](const mjModel* m, mjData* d) {
        for (int i = 0; i < m->nv; ++i) d->qvel[i] = bad;
      });
      env.reset({}, 1);
      const std::vector<double> a(env.actionDim(), 0.0);
      ASSERT_FALSE(env.step(a).done);
      ASSERT_FALSE(env.step(a).done);
      const auto before = env.observation();
      auto r = env.step(a);
      EXPECT_TRUE(r.done);
      EXPECT_EQ(r.reason, "unstable");
      EXPECT_FALSE(r.success);
      EXPECT_EQ(env.observation(), before);
      for (double v : env.observation()) EXPECT_TRUE(std::isfinite(v));
    }
  }
}

}  // namespace
}  // namespace mlps_sim
