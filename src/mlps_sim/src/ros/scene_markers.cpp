#include "mlps_sim/ros/scene_markers.h"

#include <Eigen/Geometry>

namespace mlps_sim {
namespace ros_conv {

namespace {

using visualization_msgs::Marker;

void setPose(Marker& m, const Eigen::Vector3d& p, const Eigen::Vector4d& q) {
  m.pose.position.x = p.x();
  m.pose.position.y = p.y();
  m.pose.position.z = p.z();
  m.pose.orientation.w = q[0];
  m.pose.orientation.x = q[1];
  m.pose.orientation.y = q[2];
  m.pose.orientation.z = q[3];
}

// The view's own marker (the cylinder of a capsule); the caps are added by geomMarkers.
Marker shapeMarker(const GeomView& v, double plane_half) {
  Marker m;
  m.ns = v.is_site ? v.body_name + "/sites" : v.body_name;
  m.id = 3 * v.id;
  m.action = Marker::ADD;
  setPose(m, v.pos, v.quat);
  m.color.r = static_cast<float>(v.rgba[0]);
  m.color.g = static_cast<float>(v.rgba[1]);
  m.color.b = static_cast<float>(v.rgba[2]);
  m.color.a = static_cast<float>(v.rgba[3]);
  const Eigen::Vector3d& s = v.size;
  switch (v.shape) {
    case GeomShape::Box:
    case GeomShape::Mesh:  // its size box
      m.type = Marker::CUBE;
      m.scale.x = 2 * s.x();
      m.scale.y = 2 * s.y();
      m.scale.z = 2 * s.z();
      break;
    case GeomShape::Sphere:
      m.type = Marker::SPHERE;
      m.scale.x = m.scale.y = m.scale.z = 2 * s.x();
      break;
    case GeomShape::Ellipsoid:
      m.type = Marker::SPHERE;
      m.scale.x = 2 * s.x();
      m.scale.y = 2 * s.y();
      m.scale.z = 2 * s.z();
      break;
    case GeomShape::Cylinder:
    case GeomShape::Capsule:
      m.type = Marker::CYLINDER;
      m.scale.x = m.scale.y = 2 * s.x();
      m.scale.z = 2 * s.y();
      break;
    case GeomShape::Plane: {  // a thin slab just under the surface (its local z)
      m.type = Marker::CUBE;
      m.scale.x = 2 * (s.x() > 0 ? s.x() : plane_half);
      m.scale.y = 2 * (s.y() > 0 ? s.y() : plane_half);
      m.scale.z = 0.01;
      const Eigen::Quaterniond q(v.quat[0], v.quat[1], v.quat[2], v.quat[3]);
      setPose(m, v.pos - q * Eigen::Vector3d(0, 0, 0.005), v.quat);
      break;
    }
  }
  return m;
}

}  // namespace

visualization_msgs::MarkerArray geomMarkers(const std::vector<GeomView>& views, bool clear_first,
                                            double plane_half, const ros::Time& stamp,
                                            const std::string& frame_id) {
  visualization_msgs::MarkerArray arr;
  if (clear_first) {
    Marker clear;
    clear.action = Marker::DELETEALL;
    arr.markers.push_back(clear);
  }
  for (const auto& v : views) {
    arr.markers.push_back(shapeMarker(v, plane_half));
    if (v.shape != GeomShape::Capsule) continue;
    const Eigen::Quaterniond q(v.quat[0], v.quat[1], v.quat[2], v.quat[3]);
    for (int end : {1, 2}) {  // the caps: spheres at the cylinder's ends
      Marker cap = shapeMarker(v, plane_half);
      cap.id += end;
      cap.type = Marker::SPHERE;
      cap.scale.x = cap.scale.y = cap.scale.z = 2 * v.size.x();
      const double half = end == 1 ? v.size.y() : -v.size.y();
      setPose(cap, v.pos + q * Eigen::Vector3d(0, 0, half), v.quat);
      arr.markers.push_back(cap);
    }
  }
  for (auto& m : arr.markers) {
    m.header.stamp = stamp;
    m.header.frame_id = frame_id;
  }
  return arr;
}

visualization_msgs::Marker pathMarker(const std::vector<Eigen::Vector3d>& points, double width,
                                      const ros::Time& stamp, const std::string& frame_id) {
  Marker m;
  m.header.stamp = stamp;
  m.header.frame_id = frame_id;
  m.ns = "path";
  m.id = 0;
  if (points.empty()) {
    m.action = Marker::DELETE;
    return m;
  }
  m.action = Marker::ADD;
  m.type = Marker::LINE_STRIP;
  m.pose.orientation.w = 1.0;
  m.scale.x = width;
  m.color.r = 1.0f;
  m.color.g = 0.85f;
  m.color.b = 0.1f;
  m.color.a = 1.0f;
  m.points.reserve(points.size());
  for (const auto& p : points) {
    geometry_msgs::Point q;
    q.x = p.x();
    q.y = p.y();
    q.z = p.z();
    m.points.push_back(q);
  }
  return m;
}

}  // namespace ros_conv
}  // namespace mlps_sim
