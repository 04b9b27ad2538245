#include <gtest/gtest.h>

#include <map>

#include "coffee_test_helpers.h"
#include "mlps_sim/model_geoms.h"
#include "mlps_sim/scene.h"
#include "test_helpers.h"

namespace mlps_sim {
namespace {

std::map<std::string, GeomView> byName(const std::vector<GeomView>& views) {
  std::map<std::string, GeomView> out;
  for (const auto& v : views) out[v.name] = v;
  return out;
}

// Every scene primitive is drawn where MuJoCo has it: a viewer that lists the model's geoms shows
// the task's walls, doors, coins and goals (the visual-only ones as sites) and the robot.
void expectSceneListed(const Env& env) {
  const auto views = byName(listGeoms(env.model(), env.data()));
  for (const auto& p : env.scene().primitives) {
    SCOPED_TRACE(p.name);
    ASSERT_EQ(views.count(p.name), 1u);
    const auto& v = views.at(p.name);
    EXPECT_EQ(v.is_site, !p.collides && !p.dynamic);
    EXPECT_EQ(v.is_static, !p.dynamic);
    if (!p.dynamic) {
      EXPECT_LT((v.pos - p.pos).norm(), 1e-6);
    }
    EXPECT_LT((v.rgba - p.rgba).norm(), 1e-6);
    if (p.shape == Shape::Box) {
      EXPECT_LT((v.size - p.size).norm(), 1e-6);
    }
  }
}

TEST(ModelGeoms, ListsTheCourseAndThePointRobotWithTheirPoses) {
  auto env = test::makeEnv("point", "course");
  env->resetSampled(3);
  expectSceneListed(*env);
  const auto all = listGeoms(env->model(), env->data());
  EXPECT_EQ(all.size(), env->scene().primitives.size() + 1);  // + the point's sphere
  const auto robot = byName(all).at("point_geom");
  EXPECT_FALSE(robot.is_static);
  EXPECT_EQ(robot.shape, GeomShape::Sphere);
  EXPECT_DOUBLE_EQ(robot.size.x(), 0.5);
  EXPECT_EQ(robot.body_name, "point");

  for (int i = 0; i < 20; ++i) env->step(std::vector<double>{1.0, 1.0});
  const auto moving = listGeoms(env->model(), env->data(), true);
  ASSERT_EQ(moving.size(), 1u);
  EXPECT_EQ(moving[0].name, "point_geom");
  EXPECT_LT((moving[0].pos - env->robot().basePosition(env->data())).norm(), 1e-6);
  EXPECT_GT(moving[0].pos.x() - robot.pos.x(), 0.1);  // it moved, and the list follows it
}

TEST(ModelGeoms, ListsTheCoffeeSceneWithTheMugMovingAndTheGripperParts) {
  auto env = test::coffeeEnv("coffee_push");
  env->resetSampled(1);
  expectSceneListed(*env);
  const auto views = byName(listGeoms(env->model(), env->data()));
  ASSERT_EQ(views.count("gripper_palm"), 1u);
  EXPECT_FALSE(views.at("gripper_palm").is_static);
  EXPECT_EQ(views.at("gripper_tcp").is_site, true);
  for (const auto& v : listGeoms(env->model(), env->data(), true)) EXPECT_FALSE(v.is_static);
}

TEST(ModelGeoms, NamesTheShapes) {
  EXPECT_STREQ(toString(GeomShape::Capsule), "capsule");
  EXPECT_STREQ(toString(GeomShape::Plane), "plane");
  EXPECT_TRUE(listGeoms(nullptr, nullptr).empty());
}

}  // namespace
}  // namespace mlps_sim
