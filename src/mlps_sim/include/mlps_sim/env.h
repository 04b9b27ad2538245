// An environment = robot x task family. reset(task) / step(action) -> obs, reward, done, success.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "mlps_sim/collision_culling.h"
#include "mlps_sim/mujoco_handles.h"
#include "mlps_sim/robot.h"
#include "mlps_sim/task.h"

namespace mlps_sim {

struct StepResult {
  double reward = 0.0;
  bool done = false;
  bool truncated = false;  // done because of the horizon (bootstrap through it in RL)
  bool success = false;
  std::string reason;  // "" while running; success, timeout, fell, unhealthy, unstable, ...
  bool subtask_done = false;
  int subtasks_completed = 0;
};

class Env {
 public:
  Env(std::unique_ptr<Robot> robot, std::unique_ptr<TaskFamily> family);
  ~Env();
  Env(const Env&) = delete;
  Env& operator=(const Env&) = delete;

  const Robot& robot() const { return *robot_; }
  const TaskFamily& family() const { return *family_; }
  int actionDim() const { return robot_->actionDim(); }
  int horizon() const { return family_->horizon(); }
  const ObsLayout& layout() const { return layout_; }
  double controlDt() const;

  // Starts an episode of the task with these hidden parameters; the seed drives reset noise.
  // Compiles the scene on first use of a parameter value (compiled models are cached).
  const std::vector<double>& reset(const TaskParams& params, std::uint64_t seed);
  // Samples the task from the seed, then resets.
  const std::vector<double>& resetSampled(std::uint64_t seed);

  // Throws std::invalid_argument (naming the expected length) for a wrong length or a
  // non-finite value; no step is taken then. Must not be called after done.
  StepResult step(const double* action, std::size_t n);
  StepResult step(const std::vector<double>& action) { return step(action.data(), action.size()); }

  const std::vector<double>& observation() const { return obs_; }
  const TaskParams& params() const { return params_; }
  const Task& task() const { return *task_; }
  const Scene& scene() const { return scene_; }
  const mjModel* model() const { return model_; }
  const mjData* data() const { return data_; }
  int episodeStep() const { return step_; }
  bool done() const { return done_; }
  // The MJCF text of the current scene (for debugging and viewers).
  const std::string& mjcf() const { return xml_; }

  // Static geoms out of every moving geom's reach skip collision tests (collision_culling.h);
  // physics is unchanged. A margin <= 0 turns it off (for comparisons); applies from the next
  // reset. The current model's culling, for its counters.
  void setCollisionCullingMargin(double margin_m) { culling_margin_ = margin_m; }
  const CollisionCulling& collisionCulling() const;

 private:
  struct CachedModel {
    ModelPtr model;
    DataPtr data;
    CollisionCulling culling;
  };
  void observe();
  bool unstable() const;

  std::unique_ptr<Robot> robot_;
  std::unique_ptr<TaskFamily> family_;
  std::unique_ptr<Task> task_;
  std::map<std::string, CachedModel> cache_;  // keyed by scene MJCF
  Scene scene_;
  std::string xml_;
  mjModel* model_ = nullptr;
  mjData* data_ = nullptr;
  CollisionCulling* culling_ = nullptr;
  double culling_margin_ = CollisionCulling::kDefaultMargin;
  ObsLayout layout_;
  std::vector<double> obs_;
  TaskParams params_;
  Rng rng_;
  int step_ = 0;
  bool done_ = true;
};

// Builds the scene MJCF: the robot's document with the task's geometry spliced in.
std::string buildSceneMjcf(const Robot& robot, const Scene& scene);

// Convenience: robot and family by registry name with their config sections.
std::unique_ptr<Env> makeEnv(const std::string& robot, const ConfigReader& robot_cfg,
                             const std::string& family, const ConfigReader& family_cfg);

}  // namespace mlps_sim
