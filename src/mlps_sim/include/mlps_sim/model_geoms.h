// What a viewer draws of a compiled MuJoCo model: its visible geoms and sites as plain structs
// (shape, size, world pose, colour, body, static or moving), read from the model and the current
// state. sim_node converts them to rviz markers; nothing here knows about ROS.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mlps_sim {

enum class GeomShape { Plane, Sphere, Capsule, Ellipsoid, Cylinder, Box, Mesh };

const char* toString(GeomShape shape);

struct GeomView {
  std::string name;  // the geom's (or site's) name; "<body>/geom<i>" when it has none
  GeomShape shape = GeomShape::Box;
  // MuJoCo's size: box half extents; sphere (radius); capsule and cylinder (radius, half
  // length); ellipsoid semi-axes; plane (half x, half y; 0 = infinite); mesh: as MuJoCo sizes it.
  Eigen::Vector3d size = Eigen::Vector3d::Zero();
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();  // world frame, from mjData (geom_xpos)
  Eigen::Vector4d quat{1, 0, 0, 0};               // w, x, y, z; capsules and cylinders along z
  Eigen::Vector4d rgba{0.5, 0.5, 0.5, 1.0};       // the material's colour when it has one
  int id = 0;    // MuJoCo geom id (site id for a site): stable across lists of one model
  int body = 0;  // MuJoCo body id (0 = world)
  std::string body_name;
  bool is_static = true;  // welded to the world: its pose never changes within an episode
  bool is_site = false;   // a site (visual only: coins, goals, markers), not a geom
};

// The geoms and sites MuJoCo's viewer shows by default (groups 0-2, alpha > 0), in model order:
// the geoms first, then the sites. Poses come from `data` (valid after mj_forward or a step);
// with `moving_only`, just those not welded to the world. A pose that is not finite (after an
// unstable step) is left out.
std::vector<GeomView> listGeoms(const mjModel* model, const mjData* data, bool moving_only = false);

}  // namespace mlps_sim
