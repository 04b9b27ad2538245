#include "mlps_sim/ros/conversions.h"

#include <cmath>

namespace mlps_sim {
namespace ros_conv {

ros::Time simTime(std::uint64_t ticks, double dt) {
  const auto dt_ns = static_cast<std::uint64_t>(std::llround(dt * 1e9));
  ros::Time t;
  t.fromNSec(ticks * dt_ns);
  return t;
}

void fillLayout(const ObsLayout& layout, std::vector<mlps_msgs::LayoutEntry>& out) {
  out.clear();
  out.reserve(layout.entries().size());
  for (const auto& e : layout.entries()) {
    mlps_msgs::LayoutEntry m;
    m.name = e.name;
    m.start = static_cast<std::uint32_t>(e.start);
    m.size = static_cast<std::uint32_t>(e.size);
    out.push_back(m);
  }
}

ObsLayout layoutFromMsg(const std::vector<mlps_msgs::LayoutEntry>& entries) {
  ObsLayout l;
  for (const auto& e : entries) {
    if (static_cast<int>(e.start) != l.size()) {
      throw std::invalid_argument(
          "observation layout entry '" + e.name + "' starts at " + std::to_string(e.start) +
          "; expected " + std::to_string(l.size()) + " (entries must be contiguous and in order)");
    }
    l.add(e.name, static_cast<int>(e.size));
  }
  return l;
}

mlps_msgs::Observation toObservationMsg(const std::vector<double>& obs, const ObsLayout& layout,
                                        const ObsInfo& info, const ros::Time& stamp,
                                        const std::string& frame_id) {
  mlps_msgs::Observation m;
  m.header.stamp = stamp;
  m.header.frame_id = frame_id;
  m.episode = info.episode;
  m.step = info.step;
  m.data = obs;
  fillLayout(layout, m.layout);
  if (info.result) {
    m.reward = info.result->reward;
    m.done = info.result->done;
    m.success = info.result->success;
    m.subtask_done = info.result->subtask_done;
    m.reason = info.result->reason;
  }
  return m;
}

std::string actionError(const std::vector<double>& action, int action_dim) {
  if (static_cast<int>(action.size()) != action_dim)
    return "command has length " + std::to_string(action.size()) + "; expected length " +
           std::to_string(action_dim) + " (the robot's action dim)";
  for (size_t i = 0; i < action.size(); ++i) {
    if (!std::isfinite(action[i]))
      return "command data[" + std::to_string(i) + "] is " + std::to_string(action[i]) +
             "; every value must be finite (expected length " + std::to_string(action_dim) + ")";
  }
  return "";
}

std::optional<std::vector<double>> commandToAction(const mlps_msgs::Command& cmd, int action_dim,
                                                   std::string& error) {
  error = actionError(cmd.data, action_dim);
  if (!error.empty()) return std::nullopt;
  return cmd.data;
}

geometry_msgs::TransformStamped baseTransform(const Robot& robot, const mjData* data,
                                              const ros::Time& stamp, const std::string& world,
                                              const std::string& base) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = stamp;
  t.header.frame_id = world;
  t.child_frame_id = base;
  const Eigen::Vector3d p = robot.basePosition(data);
  const Eigen::Vector4d q = robot.baseOrientation(data);  // w, x, y, z
  t.transform.translation.x = p.x();
  t.transform.translation.y = p.y();
  t.transform.translation.z = p.z();
  t.transform.rotation.w = q[0];
  t.transform.rotation.x = q[1];
  t.transform.rotation.y = q[2];
  t.transform.rotation.z = q[3];
  return t;
}

namespace {
visualization_msgs::Marker primitiveMarker(const Primitive& p, int id, const mjModel* model,
                                           const mjData* data) {
  visualization_msgs::Marker m;
  m.ns = toString(p.kind);
  m.id = id;
  m.action = visualization_msgs::Marker::ADD;
  Eigen::Vector3d pos = p.pos;
  Eigen::Vector4d quat(1, 0, 0, 0);
  if (p.dynamic && model && data) {
    // A dynamic primitive is a body of the same name (see primitiveToMjcf).
    const int b = mj_name2id(model, mjOBJ_BODY, p.name.c_str());
    if (b >= 0) {
      const Eigen::Vector3d x(data->xpos[3 * b], data->xpos[3 * b + 1], data->xpos[3 * b + 2]);
      const Eigen::Vector4d q(data->xquat[4 * b], data->xquat[4 * b + 1], data->xquat[4 * b + 2],
                              data->xquat[4 * b + 3]);
      // After an unstable step the state may be NaN: keep the model pose rather than garbage.
      if (x.allFinite() && q.allFinite()) {
        pos = x;
        quat = q;
      }
    }
  }
  m.pose.position.x = pos.x();
  m.pose.position.y = pos.y();
  m.pose.position.z = pos.z();
  m.pose.orientation.w = quat[0];
  m.pose.orientation.x = quat[1];
  m.pose.orientation.y = quat[2];
  m.pose.orientation.z = quat[3];
  switch (p.shape) {
    case Shape::Box:
      m.type = visualization_msgs::Marker::CUBE;
      m.scale.x = 2 * p.size.x();
      m.scale.y = 2 * p.size.y();
      m.scale.z = 2 * p.size.z();
      break;
    case Shape::Sphere:
      m.type = visualization_msgs::Marker::SPHERE;
      m.scale.x = m.scale.y = m.scale.z = 2 * p.size.x();
      break;
    case Shape::Cylinder:
      m.type = visualization_msgs::Marker::CYLINDER;
      m.scale.x = m.scale.y = 2 * p.size.x();
      m.scale.z = 2 * p.size.y();
      break;
    case Shape::Plane:  // a thin slab just under the surface
      m.type = visualization_msgs::Marker::CUBE;
      m.scale.x = 2 * p.size.x();
      m.scale.y = 2 * p.size.y();
      m.scale.z = 0.01;
      m.pose.position.z = pos.z() - 0.005;
      break;
  }
  m.color.r = static_cast<float>(p.rgba[0]);
  m.color.g = static_cast<float>(p.rgba[1]);
  m.color.b = static_cast<float>(p.rgba[2]);
  m.color.a = static_cast<float>(p.rgba[3]);
  m.text = p.name;  // not drawn for shapes; lets tools find a primitive by name
  return m;
}
}  // namespace

visualization_msgs::MarkerArray sceneMarkers(const Scene& scene, const mjModel* model,
                                             const mjData* data, const ros::Time& stamp,
                                             const std::string& frame_id) {
  visualization_msgs::MarkerArray arr;
  visualization_msgs::Marker clear;
  clear.header.stamp = stamp;
  clear.header.frame_id = frame_id;
  clear.action = visualization_msgs::Marker::DELETEALL;
  arr.markers.push_back(clear);
  int id = 0;
  for (const auto& p : scene.primitives) {
    auto m = primitiveMarker(p, id++, model, data);
    m.header.stamp = stamp;
    m.header.frame_id = frame_id;
    arr.markers.push_back(std::move(m));
  }
  return arr;
}

}  // namespace ros_conv
}  // namespace mlps_sim
