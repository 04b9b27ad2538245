// Task geometry as a list of primitives: rendered both into MJCF (for MuJoCo) and into rviz
// markers (by sim_node), so the two can never disagree.
#pragma once

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mlps_sim {

enum class PrimitiveKind {
  Floor,
  Wall,
  Bridge,
  Door,
  Coin,
  Box,
  Goal,
  Table,
  Machine,
  Button,
  Mug,
  Marker
};
enum class Shape { Box, Sphere, Cylinder, Plane };

const char* toString(PrimitiveKind kind);

struct Primitive {
  std::string name;  // unique within the scene; also the MuJoCo geom (and body) name
  PrimitiveKind kind = PrimitiveKind::Wall;
  Shape shape = Shape::Box;
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  // Box: half extents; sphere: (radius, -, -); cylinder: (radius, half height, -); plane: (half
  // x, half y, -), its top at pos.z (planes collide far more cheaply than boxes).
  Eigen::Vector3d size = Eigen::Vector3d::Ones();
  Eigen::Vector4d rgba{0.6, 0.6, 0.6, 1.0};
  bool collides = true;  // false: visual only (coins, goals, door markers): an MJCF site
  bool dynamic = false;  // true: a free body (box, mug) whose pose is read from mjData
  double mass = 1.0;     // only for dynamic primitives
  double friction = 1.0;
};

struct Scene {
  std::vector<Primitive> primitives;
  // Raw MJCF for parts a primitive cannot express (jointed bodies such as a spring button).
  std::string extra_worldbody;
  std::string extra_sections;  // top-level sections: <equality>, <actuator>, <contact>, ...

  Primitive& add(Primitive p);
};

// MJCF text of one primitive (a geom, or a body with a free joint when dynamic).
std::string primitiveToMjcf(const Primitive& p);

}  // namespace mlps_sim
