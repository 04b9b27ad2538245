#include "mlps_sim/families/forward.h"

#include "mlps_sim/families/corridor.h"

namespace mlps_sim {

std::unique_ptr<TaskFamily> ForwardFamily::create(const ConfigReader& r) {
  ForwardConfig c;
  r.get("horizon", c.horizon, 1, 1000000);
  r.get("forward_weight", c.forward_weight, 0.0, 100.0);
  r.get("healthy_reward", c.healthy_reward, 0.0, 100.0);
  r.get("ctrl_cost_weight", c.ctrl_cost_weight, 0.0, 100.0);
  r.get("floor_half_size", c.floor_half_size, 5.0, 1000.0);
  r.rejectUnknownKeys();
  return std::make_unique<ForwardFamily>(c);
}

std::unique_ptr<Task> ForwardFamily::makeTask(const TaskParams& params) const {
  validate(params);
  return std::make_unique<ForwardTask>(cfg_);
}

void ForwardTask::buildScene(Scene& scene) const {
  Primitive floor = corridor::floorBox("floor", -cfg_.floor_half_size, cfg_.floor_half_size,
                                       -cfg_.floor_half_size, cfg_.floor_half_size);
  floor.shape = Shape::Plane;  // as gym's Ant: plane contacts are the cheap ones
  floor.pos.z() = 0.0;
  scene.add(floor);
}

ObsLayout ForwardTask::observationLayout(const Robot& robot) const {
  ObsLayout l;
  l.add("proprio", robot.proprioDim());  // gym's observation: qpos[2:] and qvel
  return l;
}

void ForwardTask::reset(World& world, Rng&) {
  x_before_ = world.robot.basePosition(world.data).x();
}

void ForwardTask::beforeStep(World& world) { x_before_ = world.robot.basePosition(world.data).x(); }

TaskStep ForwardTask::afterStep(World& world) {
  const double dt = world.model->opt.timestep * world.robot.frameSkip();
  const double x = world.robot.basePosition(world.data).x();
  double ctrl_sq = 0.0;
  for (int i = 0; i < world.model->nu; ++i) ctrl_sq += world.data->ctrl[i] * world.data->ctrl[i];
  TaskStep s;
  s.reward = cfg_.forward_weight * (x - x_before_) / dt + cfg_.healthy_reward -
             cfg_.ctrl_cost_weight * ctrl_sq;
  x_before_ = x;
  return s;
}

void ForwardTask::observe(const World& world, double* out) const {
  world.robot.proprio(world.data, out);
}

}  // namespace mlps_sim
