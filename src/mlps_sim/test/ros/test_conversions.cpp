#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mlps_sim/ros/conversions.h"
#include "mlps_sim/sim_config.h"

namespace mlps_sim {
namespace {

using ros_conv::commandToAction;

mlps_msgs::Command command(std::vector<double> data) {
  mlps_msgs::Command c;
  c.data = std::move(data);
  return c;
}

TEST(Conversions, CommandOfRightLengthPassesThrough) {
  std::string err;
  auto a = commandToAction(command({0.5, -1.0}), 2, err);
  ASSERT_TRUE(a.has_value()) << err;
  EXPECT_EQ(*a, (std::vector<double>{0.5, -1.0}));
}

TEST(Conversions, WrongLengthIsRejectedNamingTheExpectedLength) {
  std::string err;
  EXPECT_FALSE(commandToAction(command({1.0, 2.0, 3.0}), 2, err).has_value());
  EXPECT_NE(err.find("expected length 2"), std::string::npos) << err;
  EXPECT_NE(err.find("length 3"), std::string::npos) << err;
  EXPECT_FALSE(commandToAction(command({}), 8, err).has_value());
  EXPECT_NE(err.find("expected length 8"), std::string::npos) << err;
}

TEST(Conversions, NonFiniteValuesAreRejectedNamingTheIndex) {
  std::string err;
  EXPECT_FALSE(commandToAction(command({0.0, std::nan("")}), 2, err).has_value());
  EXPECT_NE(err.find("data[1]"), std::string::npos) << err;
  EXPECT_FALSE(
      commandToAction(command({std::numeric_limits<double>::infinity(), 0.0}), 2, err).has_value());
  EXPECT_NE(err.find("data[0]"), std::string::npos) << err;
}

TEST(Conversions, SimTimeIsExactAndMonotonic) {
  EXPECT_EQ(ros_conv::simTime(0, 0.1).toNSec(), 0u);
  EXPECT_EQ(ros_conv::simTime(3, 0.1).toNSec(), 300000000u);
  // A million steps of a dt that is not exact in binary: no drift (whole nanoseconds per step).
  EXPECT_EQ(ros_conv::simTime(1000000, 0.05).toNSec(), 50000000000000ull);  // 50000 s
  ros::Time prev = ros_conv::simTime(0, 0.02);
  for (std::uint64_t t = 1; t < 1000; ++t) {
    ros::Time now = ros_conv::simTime(t, 0.02);
    ASSERT_GT(now, prev);
    prev = now;
  }
}

TEST(Conversions, LayoutRoundTripsAndRejectsGaps) {
  ObsLayout l;
  l.add("x", 1);
  l.add("y", 1);
  l.add("proprio", 4);
  std::vector<mlps_msgs::LayoutEntry> msg;
  ros_conv::fillLayout(l, msg);
  ASSERT_EQ(msg.size(), 3u);
  EXPECT_EQ(msg[2].name, "proprio");
  EXPECT_EQ(msg[2].start, 2u);
  EXPECT_EQ(msg[2].size, 4u);
  EXPECT_TRUE(ros_conv::layoutFromMsg(msg) == l);
  msg[1].start = 5;
  EXPECT_THROW(ros_conv::layoutFromMsg(msg), std::invalid_argument);
}

TEST(Conversions, ObservationCarriesDataLayoutAndOutcome) {
  ObsLayout l;
  l.add("x", 1);
  l.add("y", 1);
  StepResult r;
  r.reward = 1.5;
  r.done = true;
  r.success = true;
  r.subtask_done = true;
  r.reason = "success";
  ros_conv::ObsInfo info{7, 42, &r};
  auto m = ros_conv::toObservationMsg({1.0, 2.0}, l, info, ros_conv::simTime(5, 0.1), "world");
  EXPECT_EQ(m.episode, 7u);
  EXPECT_EQ(m.step, 42u);
  EXPECT_EQ(m.data, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(m.layout.size(), 2u);
  EXPECT_EQ(m.header.stamp, ros_conv::simTime(5, 0.1));
  EXPECT_EQ(m.header.frame_id, "world");
  EXPECT_DOUBLE_EQ(m.reward, 1.5);
  EXPECT_TRUE(m.done);
  EXPECT_TRUE(m.success);
  EXPECT_TRUE(m.subtask_done);
  EXPECT_EQ(m.reason, "success");
  info.result = nullptr;  // right after a reset
  m = ros_conv::toObservationMsg({1.0, 2.0}, l, info, ros::Time(1), "world");
  EXPECT_FALSE(m.done);
  EXPECT_EQ(m.reward, 0.0);
  EXPECT_FALSE(m.subtask_done);
  EXPECT_EQ(m.reason, "");
}

// A real environment: the markers mirror the scene (door at the task's door_x) and the base
// transform follows the robot.
TEST(Conversions, MarkersAndTransformFollowTheEnv) {
  auto env = makeSimEnv(readSimConfig(ConfigReader::fromString("{}")));
  env->reset({-6.0}, 1);
  auto arr = ros_conv::sceneMarkers(env->scene(), env->model(), env->data(), ros::Time(2), "world");
  ASSERT_EQ(arr.markers.size(), env->scene().primitives.size() + 1);
  EXPECT_EQ(arr.markers[0].action, visualization_msgs::Marker::DELETEALL);
  int doors = 0, walls = 0, goals = 0;
  for (size_t i = 1; i < arr.markers.size(); ++i) {
    const auto& m = arr.markers[i];
    EXPECT_EQ(m.header.frame_id, "world");
    EXPECT_GT(m.scale.x, 0.0);
    if (m.ns == "door") {
      ++doors;
      EXPECT_DOUBLE_EQ(m.pose.position.x, -6.0);
      EXPECT_DOUBLE_EQ(m.pose.position.y, 10.0);
    }
    if (m.ns == "wall") ++walls;
    if (m.ns == "goal") ++goals;
  }
  EXPECT_EQ(doors, 1);
  EXPECT_GE(walls, 2);
  EXPECT_GE(goals, 1);

  for (int i = 0; i < 20; ++i) env->step({1.0, 0.0});
  auto tf = ros_conv::baseTransform(env->robot(), env->data(), ros::Time(3), "world", "point_base");
  EXPECT_EQ(tf.header.frame_id, "world");
  EXPECT_EQ(tf.child_frame_id, "point_base");
  EXPECT_NEAR(tf.transform.translation.x, env->observation()[env->layout().entry("x").start], 1e-9);
  EXPECT_GT(tf.transform.translation.x, 1.0);
  EXPECT_DOUBLE_EQ(tf.transform.rotation.w, 1.0);
}

// Dynamic bodies (the box) are drawn where MuJoCo has them, and never at a NaN pose (after an
// unstable step the state is garbage; the marker keeps the model pose).
TEST(Conversions, DynamicBodiesFollowTheStateButNeverGoNaN) {
  auto env = makeSimEnv(readSimConfig(ConfigReader::fromString("{family: {name: box}}")));
  env->resetSampled(1);
  const Primitive* box = nullptr;
  for (const auto& p : env->scene().primitives)
    if (p.dynamic) box = &p;
  ASSERT_NE(box, nullptr) << "the box family has no dynamic primitive";
  const int b = mj_name2id(env->model(), mjOBJ_BODY, box->name.c_str());
  ASSERT_GE(b, 0);
  auto* data = const_cast<mjData*>(env->data());
  data->xpos[3 * b] = box->pos.x() + 1.25;  // as if pushed
  auto find = [&](const visualization_msgs::MarkerArray& arr) {
    for (const auto& m : arr.markers)
      if (m.text == box->name) return m;
    ADD_FAILURE() << "no marker for " << box->name;
    return visualization_msgs::Marker();
  };
  auto m = find(ros_conv::sceneMarkers(env->scene(), env->model(), data, ros::Time(1), "world"));
  EXPECT_DOUBLE_EQ(m.pose.position.x, box->pos.x() + 1.25);
  data->xpos[3 * b] = std::nan("");
  m = find(ros_conv::sceneMarkers(env->scene(), env->model(), data, ros::Time(1), "world"));
  EXPECT_TRUE(std::isfinite(m.pose.position.x));
  EXPECT_DOUBLE_EQ(m.pose.position.x, box->pos.x());
}

}  // namespace
}  // namespace mlps_sim
