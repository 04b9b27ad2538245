// A robot: its MJCF, how actions drive it, and what of its state it observes. Robots are
// interchangeable under every task family; tasks only see this interface.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "mlps_sim/config_reader.h"
#include "mlps_sim/registry.h"

namespace mlps_sim {

using Rng = std::mt19937_64;

class Robot {
 public:
  virtual ~Robot() = default;

  virtual std::string name() const = 0;
  virtual int actionDim() const = 0;
  // The robot's MJCF: a whole <mujoco> document (option, defaults, the robot's bodies in
  // <worldbody>, actuators) without a floor; the scene builder adds the task's geometry.
  virtual std::string mjcf() const = 0;
  virtual int frameSkip() const = 0;

  // Resolve ids in a freshly compiled scene model.
  virtual void bind(const mjModel* model) = 0;
  // Place the robot at `start` (world frame; z is the floor height under it) with reset noise.
  virtual void reset(const mjModel* model, mjData* data, const Eigen::Vector3d& start,
                     Rng& rng) const = 0;
  // `action` has actionDim() finite entries; implementations clip to their control range.
  virtual void applyAction(const double* action, const mjModel* model, mjData* data) const = 0;

  // Base (torso / sphere / hand) position in the world.
  virtual Eigen::Vector3d basePosition(const mjData* data) const = 0;
  // Base orientation quaternion (w, x, y, z).
  virtual Eigen::Vector4d baseOrientation(const mjData* data) const = 0;
  // Shift the base in the plane (wind drift), keeping velocities.
  virtual void translateBase(const mjModel* model, mjData* data, double dx, double dy) const = 0;

  virtual int proprioDim() const = 0;
  // Proprioception (everything but planar x, y): written to out[0 .. proprioDim()).
  virtual void proprio(const mjData* data, double* out) const = 0;

  // Why the robot can no longer act (e.g. ant torso height out of range); nullopt if healthy.
  virtual std::optional<std::string> unhealthy(const mjData* data) const = 0;

  // Whether the scene gets a floor plane that stands in for the floor boxes wherever they are
  // solid under the robot (collision_culling.h): much cheaper contacts for a many-legged robot,
  // but not the boxes' physics to the bit.
  virtual bool floorPlane() const { return false; }

  // Whether the scene's MJCF merges abutting static boxes (merged_boxes.h): fewer geoms for
  // MuJoCo's pair loop, the same surfaces, not the same floats to the bit.
  virtual bool mergeStaticBoxes() const { return false; }
};

using RobotRegistry = Registry<Robot, const ConfigReader&>;
// The registry with every built-in robot registered.
RobotRegistry& robotRegistry();

}  // namespace mlps_sim
