// Proximity culling of static collision geometry. MuJoCo 2.2 tests every static geom against
// every moving geom at each collision pass (four per RK4 step), whatever the distance, so a
// course of ~50 walls and floor boxes makes the 13-geom Ant about 4x slower per step than on a
// plane. Before each control step this switches off the collisions of static geoms that no
// moving geom can reach within the step, and restores them once one can. A culled geom is
// farther than the margin from every moving geom's bounding sphere, so it could not have made a
// contact: the contact list, hence the physics, is bit-for-bit that of the unculled model as
// long as no geom moves more than the margin in one control step (counted in overruns()).
//
// The floor plane. A model may also hold a plane geom named kFloorPlaneGeom (buildSceneMjcf adds
// one for robots that ask, Robot::floorPlane()). Wherever every moving geom's reach lies over
// solid floor (the footprints of the floor boxes, static boxes whose top face is at z = 0, cover
// it) the plane collides and those boxes do not: plane contacts are far cheaper than box ones,
// and the surface is the same. Near a gap, a chasm or the floor's edge the boxes collide again
// and the plane does not. This one is a physics change (plane and box contacts differ in their
// points and count, and the seams between floor boxes vanish), unlike the culling: it applies
// whether the culling is on or off, so the two still give the same episode to the last bit.
#pragma once

#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <vector>

namespace mlps_sim {

class CollisionCulling {
 public:
  // A margin of 0 or less disables culling (update() then restores every static geom but the
  // floor boxes the floor plane stands in for).
  explicit CollisionCulling(double margin_m = kDefaultMargin) : margin_(margin_m) {}

  // Records the model's static and moving geoms; the static ones must be placed (mj_forward or
  // mj_kinematics on d). Call once per compiled model, before the first update().
  void bind(mjModel* m, const mjData* d);
  // Starts an episode (the robot was placed, not moved): sets the margin and updates.
  void restart(mjModel* m, const mjData* d, double margin_m);
  // Re-decides which static geoms collide, from the moving geoms' positions in d (those of the
  // last forward pass, i.e. of the last substep: the margin covers that lag).
  void update(mjModel* m, const mjData* d);
  // Every static geom collides again (as compiled), the floor plane does not.
  void restoreAll(mjModel* m) const;

  int staticGeoms() const { return static_cast<int>(static_.size()); }
  int activeStaticGeoms() const { return active_; }
  // Floor boxes the plane stands in for (0 without a floor plane), and whether it does now.
  int floorBoxes() const { return floor_boxes_; }
  bool floorPlaneActive() const { return plane_active_; }
  // Control steps (updates) with the floor plane colliding, since bind().
  long floorPlaneSteps() const { return plane_steps_; }
  // Control steps in which a moving geom travelled farther than the margin between updates
  // (physics may then differ from the unculled model's; 0 in every scene we ship).
  long overruns() const { return overruns_; }
  double margin() const { return margin_; }

  // 0.5 m per control step: 10 m/s at the Ant's 0.05 s, far above any robot's speed here.
  static constexpr double kDefaultMargin = 0.5;
  static constexpr const char* kFloorPlaneGeom = "floor_plane";

 private:
  struct StaticGeom {
    int id;
    int contype, conaffinity;
    Eigen::Vector2d lo, hi;  // world xy bounding box
    bool floor = false;      // a floor box: the floor plane stands in for it
  };
  double margin_;
  std::vector<StaticGeom> static_;
  std::vector<int> moving_;               // geoms of bodies that move, colliding ones
  std::vector<Eigen::Vector2d> last_xy_;  // their xy at the last update
  // The floor plane (-1: none); the footprints of the boxes with their top (floors) or bottom
  // (walls standing on them) at z = 0: where those cover the ground, the plane's surface is the
  // boxes'; the highest floor box centre (a moving geom below it might touch a side face).
  int plane_ = -1, plane_contype_ = 0, plane_conaffinity_ = 0;
  int floor_boxes_ = 0;
  std::vector<Eigen::AlignedBox2d> ground_tiles_;
  double floor_mid_z_ = 0.0;
  bool unbounded_moving_ = false;
  bool plane_active_ = false;
  long plane_steps_ = 0;
  bool planeCovers(const mjModel* m, const mjData* d, const Eigen::AlignedBox2d& reach) const;
  void setPlane(mjModel* m, bool on);
  int active_ = 0;
  long overruns_ = 0;
  bool have_last_ = false;
};

// Whether the union of `tiles` covers `area` (up to shared edges: two tiles that meet along a
// line cover it). Used for the floor plane; exact on axis-aligned boxes.
bool isCovered(const Eigen::AlignedBox2d& area, const std::vector<Eigen::AlignedBox2d>& tiles);

}  // namespace mlps_sim
