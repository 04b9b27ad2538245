// Task families (HiP-MDPs): a hidden-parameter space and, for each parameter value, a Task
// that adds geometry to the scene, observes, and scores each step.
#pragma once

#include <mujoco/mujoco.h>

#include <memory>
#include <string>
#include <vector>

#include "mlps_sim/config_reader.h"
#include "mlps_sim/observation.h"
#include "mlps_sim/registry.h"
#include "mlps_sim/robot.h"
#include "mlps_sim/scene.h"

namespace mlps_sim {

struct ParamSpec {
  std::vector<std::string> names;
  std::vector<double> lower;
  std::vector<double> upper;
  int dim() const { return static_cast<int>(names.size()); }
};

// The hidden parameters of one task. Available to evaluation code, never in the observation.
using TaskParams = std::vector<double>;

struct World {
  const mjModel* model;
  mjData* data;
  const Robot& robot;
};

// Where one subtask (barrier) of a task lies along the course (y, world frame), for traces and
// plots of an episode.
struct SubtaskSegment {
  double y0 = 0.0, y1 = 0.0;
  std::string family;  // the barrier's task family
};

struct TaskStep {
  double reward = 0.0;
  bool done = false;
  bool success = false;
  std::string reason;          // why done: "success", "fell", ...
  bool subtask_done = false;   // a barrier / subtask was completed this step
  int subtasks_completed = 0;  // completed so far in the episode
};

class Task {
 public:
  virtual ~Task() = default;
  // Static and dynamic geometry; names must be unique.
  virtual void buildScene(Scene& scene) const = 0;
  virtual ObsLayout observationLayout(const Robot& robot) const = 0;
  // Where the robot starts (world frame, z = floor height).
  virtual Eigen::Vector3d robotStart() const = 0;
  // Called once per compiled model, to resolve body/geom ids.
  virtual void bind(const mjModel* model) { (void)model; }
  // Called after the robot is reset; places dynamic bodies and clears episode state.
  virtual void reset(World& world, Rng& rng) = 0;
  // Called before each control step (e.g. wind drift).
  virtual void beforeStep(World& world) { (void)world; }
  // Called after each control step.
  virtual TaskStep afterStep(World& world) = 0;
  virtual void observe(const World& world, double* out) const = 0;
  // Number of subtasks (barriers) in the task; 1 for single-family tasks.
  virtual int subtaskCount() const { return 1; }
  // One per subtask, in order, for tasks laid out along a course (corridor tasks); empty (the
  // default) for tasks that have no such layout.
  virtual std::vector<SubtaskSegment> subtaskSegments() const { return {}; }
};

class TaskFamily {
 public:
  virtual ~TaskFamily() = default;
  virtual std::string name() const = 0;
  virtual const ParamSpec& paramSpec() const = 0;
  virtual int horizon() const = 0;
  virtual TaskParams sample(Rng& rng) const;
  // Throws ConfigError naming the parameter, its value and its range.
  virtual void validate(const TaskParams& params) const;
  virtual std::unique_ptr<Task> makeTask(const TaskParams& params) const = 0;
};

// n tasks from a Latin hypercube over the family's parameter ranges: each parameter's range is
// cut into n equal strata and every stratum holds exactly one task (the strata of different
// parameters are paired by independent random permutations). Few training tasks then cover the
// range evenly, where n independent uniform draws leave gaps (16 uniform doors in [-10, 10] can
// leave a 4 m stretch with one door or none).
std::vector<TaskParams> sampleLatinHypercube(const TaskFamily& family, int n, Rng& rng);

using TaskFamilyRegistry = Registry<TaskFamily, const ConfigReader&>;
// The registry with every built-in family registered.
TaskFamilyRegistry& taskFamilyRegistry();

}  // namespace mlps_sim
