// The obstacle-course world: a corridor along +y made of barrier segments. A single-family task
// is one barrier followed by its goal; a course is N barriers back to back, each starting where
// the previous one's goal is, so skills see the same local frame in both.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "mlps_sim/task.h"

namespace mlps_sim {

struct CorridorConfig {
  double half_width = 12.0;  // corridor spans x in [-half_width, half_width]
  double wall_height = 1.0;
  double wall_thickness = 0.25;  // half thickness
  double goal_radius = 1.0;      // reaching a goal = planar distance <= this
  double fall_z = -0.3;          // base below this height = fell into a gap
  double pit_depth = 3.0;        // gaps have a catch floor this far down
  double start_pad = 4.0;        // floor behind the start
};
CorridorConfig readCorridorConfig(const ConfigReader& r);

// Barrier-local frame: the barrier's start is (0, 0); its goal is (0, length()).
class Barrier {
 public:
  virtual ~Barrier() = default;
  virtual std::string family() const = 0;
  virtual double midlane() const = 0;
  virtual double length() const = 0;
  // Floor, walls and markers of the segment starting at world y = origin_y; every name begins
  // with prefix so that several barriers can share a scene.
  virtual void buildScene(double origin_y, const std::string& prefix, Scene& scene) const = 0;
  virtual void bind(const mjModel* model, const std::string& prefix) {
    (void)model;
    (void)prefix;
  }
  // Episode start: place dynamic bodies (origin_y = this segment's world y).
  virtual void reset(World& world, double origin_y) {
    (void)world;
    (void)origin_y;
  }
  // The robot enters this barrier at `local` (episode start or after the previous barrier).
  virtual void begin(const Eigen::Vector2d& local) = 0;
  virtual void beforeStep(World& world, const Eigen::Vector2d& local) {
    (void)world;
    (void)local;
  }
  // Dense reward of this step (progress and bonuses); sets `passed` once the barrier's goal is
  // reached under its rules.
  virtual double step(const World& world, const Eigen::Vector2d& local, bool& passed) = 0;
  virtual int coinsGathered() const { return 0; }
};

enum class CorridorReward { Dense, Sparse, DenseAndSparse };

struct CourseRewards {
  double per_barrier = 5.0;
  double final_goal = 100.0;
};

class CorridorTask : public Task {
 public:
  CorridorTask(std::vector<std::unique_ptr<Barrier>> barriers, CorridorConfig cfg,
               CorridorReward mode, CourseRewards rewards = {});

  void buildScene(Scene& scene) const override;
  ObsLayout observationLayout(const Robot& robot) const override;
  Eigen::Vector3d robotStart() const override { return {0.0, 0.0, 0.0}; }
  void bind(const mjModel* model) override;
  void reset(World& world, Rng& rng) override;
  void beforeStep(World& world) override;
  TaskStep afterStep(World& world) override;
  void observe(const World& world, double* out) const override;
  int subtaskCount() const override { return static_cast<int>(barriers_.size()); }
  std::vector<SubtaskSegment> subtaskSegments() const override;

  // Hands the barriers over, so that a course can be composed from single-family tasks made by
  // their own families (one validation path); this task is unusable afterwards.
  std::vector<std::unique_ptr<Barrier>> releaseBarriers();

  int current() const { return current_; }
  const Barrier& barrier(int i) const { return *barriers_.at(i); }
  double origin(int i) const { return origins_.at(i); }

 private:
  Eigen::Vector2d local(const World& world) const;
  static std::string prefix(int i) { return "b" + std::to_string(i) + "_"; }

  std::vector<std::unique_ptr<Barrier>> barriers_;
  std::vector<double> origins_;
  CorridorConfig cfg_;
  CorridorReward mode_;
  CourseRewards rewards_;
  int current_ = 0;
  int completed_ = 0;
};

// Geometry and config helpers shared by the barriers.
namespace corridor {
// Reads `key` as [lo, hi] with limit_lo <= lo <= hi <= limit_hi (a hidden-parameter range);
// `value` keeps its default when the key is absent.
void readRange(const ConfigReader& r, const std::string& key, std::vector<double>& value,
               double limit_lo, double limit_hi);
Primitive floorBox(const std::string& name, double x0, double x1, double y0, double y1);
Primitive wallBox(const std::string& name, const CorridorConfig& cfg, double x0, double x1,
                  double y0, double y1);
Primitive marker(const std::string& name, PrimitiveKind kind, const Eigen::Vector3d& pos,
                 double radius, const Eigen::Vector4d& rgba);
// Side walls of a segment [y0, y1].
void addSideWalls(const std::string& prefix, const CorridorConfig& cfg, double y0, double y1,
                  Scene& scene);
// Catch floor under a gap, so that a fallen robot rests instead of falling forever.
void addPit(const std::string& name, const CorridorConfig& cfg, double x0, double x1, double y0,
            double y1, Scene& scene);
}  // namespace corridor

}  // namespace mlps_sim
