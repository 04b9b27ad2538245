#include <gtest/gtest.h>

#include "mlps_sim/ros/scene_markers.h"

namespace mlps_sim {
namespace {

using visualization_msgs::Marker;

GeomView view(GeomShape shape, Eigen::Vector3d size, int id) {
  GeomView v;
  v.shape = shape;
  v.size = size;
  v.id = id;
  v.body_name = "leg";
  v.pos = Eigen::Vector3d(1, 2, 3);
  v.rgba = Eigen::Vector4d(0.1, 0.2, 0.3, 0.4);
  return v;
}

TEST(SceneMarkers, ACapsuleIsACylinderWithTwoSphericalCapsAtItsEnds) {
  auto a = ros_conv::geomMarkers({view(GeomShape::Capsule, {0.1, 0.5, 0}, 4)}, true, 50.0,
                                 ros::Time(2), "world");
  ASSERT_EQ(a.markers.size(), 4u);
  EXPECT_EQ(a.markers[0].action, Marker::DELETEALL);
  EXPECT_EQ(a.markers[1].type, Marker::CYLINDER);
  EXPECT_EQ(a.markers[1].id, 12);
  EXPECT_DOUBLE_EQ(a.markers[1].scale.z, 1.0);  // 2 x the half length
  EXPECT_DOUBLE_EQ(a.markers[1].scale.x, 0.2);
  EXPECT_EQ(a.markers[2].type, Marker::SPHERE);
  EXPECT_EQ(a.markers[2].id, 13);
  EXPECT_DOUBLE_EQ(a.markers[2].pose.position.z, 3.5);  // along the capsule's z (identity here)
  EXPECT_DOUBLE_EQ(a.markers[3].pose.position.z, 2.5);
  for (const auto& m : a.markers) {
    EXPECT_EQ(m.header.frame_id, "world");
    EXPECT_EQ(m.header.stamp, ros::Time(2));
  }
  EXPECT_EQ(a.markers[1].ns, "leg");
  EXPECT_FLOAT_EQ(a.markers[1].color.a, 0.4f);
}

TEST(SceneMarkers, AnInfinitePlaneIsASlabUnderItsSurfaceAndSitesHaveTheirNamespace) {
  auto plane = view(GeomShape::Plane, {0, 0, 1}, 0);
  auto site = view(GeomShape::Sphere, {0.2, 0, 0}, 0);
  site.is_site = true;
  auto a = ros_conv::geomMarkers({plane, site}, false, 30.0, ros::Time(1), "world");
  ASSERT_EQ(a.markers.size(), 2u);  // no DELETEALL: an update
  EXPECT_EQ(a.markers[0].type, Marker::CUBE);
  EXPECT_DOUBLE_EQ(a.markers[0].scale.x, 60.0);
  EXPECT_DOUBLE_EQ(a.markers[0].scale.z, 0.01);
  EXPECT_DOUBLE_EQ(a.markers[0].pose.position.z, 2.995);
  EXPECT_EQ(a.markers[1].ns, "leg/sites");
  EXPECT_DOUBLE_EQ(a.markers[1].scale.y, 0.4);
}

TEST(SceneMarkers, ThePathIsALineStripAndAnEmptyOneDeletesIt) {
  auto m = ros_conv::pathMarker({{0, 0, 0.5}, {1, 0, 0.5}}, 0.1, ros::Time(1), "world");
  EXPECT_EQ(m.type, Marker::LINE_STRIP);
  EXPECT_EQ(m.action, Marker::ADD);
  ASSERT_EQ(m.points.size(), 2u);
  EXPECT_DOUBLE_EQ(m.points[1].x, 1.0);
  EXPECT_DOUBLE_EQ(m.scale.x, 0.1);
  EXPECT_EQ(ros_conv::pathMarker({}, 0.1, ros::Time(1), "world").action, Marker::DELETE);
}

}  // namespace
}  // namespace mlps_sim
