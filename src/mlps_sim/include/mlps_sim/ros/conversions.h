// Pure message <-> core conversions used by sim_node (and by any node that consumes its
// observations). No node handles, no globals: unit-tested without a roscore.
#pragma once

#include <geometry_msgs/TransformStamped.h>
#include <mlps_msgs/Command.h>
#include <mlps_msgs/Observation.h>
#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mlps_sim/env.h"
#include "mlps_sim/observation.h"
#include "mlps_sim/scene.h"

namespace mlps_sim {
namespace ros_conv {

// Sim time after `ticks` control steps of `dt` seconds, in whole nanoseconds so that it never
// drifts or runs backward however long the session.
ros::Time simTime(std::uint64_t ticks, double dt);

void fillLayout(const ObsLayout& layout, std::vector<mlps_msgs::LayoutEntry>& out);
ObsLayout layoutFromMsg(const std::vector<mlps_msgs::LayoutEntry>& entries);

struct ObsInfo {
  std::uint64_t episode = 0;
  std::uint32_t step = 0;
  const StepResult* result = nullptr;  // outcome of the step that led here; null after a reset
};
mlps_msgs::Observation toObservationMsg(const std::vector<double>& obs, const ObsLayout& layout,
                                        const ObsInfo& info, const ros::Time& stamp,
                                        const std::string& frame_id);

// Why `action` is not a valid command ("" if it is): a wrong length (naming the expected one) or
// the first NaN/Inf (naming its index).
std::string actionError(const std::vector<double>& action, int action_dim);
// The command's action, or nullopt with `error` naming the expected length (wrong length) or
// the offending index (NaN/Inf).
std::optional<std::vector<double>> commandToAction(const mlps_msgs::Command& cmd, int action_dim,
                                                   std::string& error);

// world -> base transform of the robot in the current state.
geometry_msgs::TransformStamped baseTransform(const Robot& robot, const mjData* data,
                                              const ros::Time& stamp, const std::string& world,
                                              const std::string& base);

// One marker per scene primitive (namespace = its kind: wall, door, coin, ...); dynamic bodies
// (box, mug) at their current pose in `data` (model/data may be null: the model poses). The
// first marker is a DELETEALL so that a new task's scene replaces the old one.
visualization_msgs::MarkerArray sceneMarkers(const Scene& scene, const mjModel* model,
                                             const mjData* data, const ros::Time& stamp,
                                             const std::string& frame_id);

}  // namespace ros_conv
}  // namespace mlps_sim
