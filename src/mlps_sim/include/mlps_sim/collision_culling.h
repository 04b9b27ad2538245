// Proximity culling of static collision geometry. MuJoCo 2.2 tests every static geom against
// every moving geom at each collision pass (four per RK4 step), whatever the distance, so a
// course of ~50 walls and floor boxes makes the 13-geom Ant about 4x slower per step than on a
// plane. Before each control step this switches off the collisions of static geoms that no
// moving geom can reach within the step, and restores them once one can. A culled geom is
// farther than the margin from every moving geom's bounding sphere, so it could not have made a
// contact: the contact list, hence the physics, is bit-for-bit that of the unculled model as
// long as no geom moves more than the margin in one control step (counted in overruns()).
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>

#include <vector>

namespace mlps_sim {

class CollisionCulling {
 public:
  // A margin of 0 or less disables culling (update() then restores every geom).
  explicit CollisionCulling(double margin_m = kDefaultMargin) : margin_(margin_m) {}

  // Records the model's static and moving geoms; the static ones must be placed (mj_forward or
  // mj_kinematics on d). Call once per compiled model, before the first update().
  void bind(mjModel* m, const mjData* d);
  // Starts an episode (the robot was placed, not moved): sets the margin and updates.
  void restart(mjModel* m, const mjData* d, double margin_m);
  // Re-decides which static geoms collide, from the moving geoms' positions in d (those of the
  // last forward pass, i.e. of the last substep: the margin covers that lag).
  void update(mjModel* m, const mjData* d);
  // Every static geom collides again (as compiled).
  void restoreAll(mjModel* m) const;

  int staticGeoms() const { return static_cast<int>(static_.size()); }
  int activeStaticGeoms() const { return active_; }
  // Control steps in which a moving geom travelled farther than the margin between updates
  // (physics may then differ from the unculled model's; 0 in every scene we ship).
  long overruns() const { return overruns_; }
  double margin() const { return margin_; }

  // 0.5 m per control step: 10 m/s at the Ant's 0.05 s, far above any robot's speed here.
  static constexpr double kDefaultMargin = 0.5;

 private:
  struct StaticGeom {
    int id;
    int contype, conaffinity;
    Eigen::Vector2d lo, hi;  // world xy bounding box
  };
  double margin_;
  std::vector<StaticGeom> static_;
  std::vector<int> moving_;               // geoms of bodies that move, colliding ones
  std::vector<Eigen::Vector2d> last_xy_;  // their xy at the last update
  int active_ = 0;
  long overruns_ = 0;
  bool have_last_ = false;
};

}  // namespace mlps_sim
