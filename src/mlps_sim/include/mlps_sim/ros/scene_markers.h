// rviz markers of what sim_node simulates: the model's geoms and sites (listGeoms) and the path
// of the robot's base. Pure conversions, unit-tested without a roscore.
#pragma once

#include <ros/time.h>
#include <visualization_msgs/MarkerArray.h>

#include <Eigen/Core>

#include <string>
#include <vector>

#include "mlps_sim/model_geoms.h"

namespace mlps_sim {
namespace ros_conv {

// One marker per view (a capsule: a cylinder and two spheres); namespace = the body's name
// ("<body>/sites" for sites), id from the MuJoCo id, so that an array of the moving views
// updates the markers of a full one in place. `clear_first`: a DELETEALL first, so that a new
// episode's scene replaces the old one. An infinite plane is drawn `plane_half` m each way.
visualization_msgs::MarkerArray geomMarkers(const std::vector<GeomView>& views, bool clear_first,
                                            double plane_half, const ros::Time& stamp,
                                            const std::string& frame_id);

// The robot's base path as a LINE_STRIP (namespace "path", id 0) of `width` m; an empty path is
// a DELETE of that marker (rviz drops a strip of fewer than two points anyway).
visualization_msgs::Marker pathMarker(const std::vector<Eigen::Vector3d>& points, double width,
                                      const ros::Time& stamp, const std::string& frame_id);

}  // namespace ros_conv
}  // namespace mlps_sim
