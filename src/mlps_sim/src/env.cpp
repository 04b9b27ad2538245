#include "mlps_sim/env.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mlps_sim/merged_boxes.h"

namespace mlps_sim {

std::string buildSceneMjcf(const Robot& robot, const Scene& scene) {
  std::string doc = robot.mjcf();
  auto close = doc.rfind("</mujoco>");
  if (close == std::string::npos) throw std::runtime_error("robot MJCF has no </mujoco>");
  std::ostringstream os;
  os << "<worldbody>\n"
     << "<light name=\"sun\" directional=\"true\" pos=\"0 0 30\" dir=\"0 0 -1\"/>\n";
  const std::vector<Primitive> primitives =
      robot.mergeStaticBoxes() ? mergeStaticBoxes(scene.primitives) : scene.primitives;
  for (const auto& p : primitives) os << primitiveToMjcf(p) << "\n";
  if (robot.floorPlane()) {
    // The floor plane at the floor boxes' top (collision_culling.h), with their friction, in a
    // geom group that renders hidden; the culling switches it on where the floor is solid.
    for (const auto& p : primitives) {
      if (p.kind != PrimitiveKind::Floor || p.shape != Shape::Box || !p.collides) continue;
      os << "<geom name=\"" << CollisionCulling::kFloorPlaneGeom
         << "\" type=\"plane\" size=\"0 0 1\" group=\"4\" rgba=\"0 0 0 0\" friction=\""
         << p.friction << " 0.005 0.0001\"/>\n";
      break;
    }
  }
  os << scene.extra_worldbody << "\n</worldbody>\n" << scene.extra_sections << "\n";
  doc.insert(close, os.str());
  return doc;
}

Env::Env(std::unique_ptr<Robot> robot, std::unique_ptr<TaskFamily> family)
    : robot_(std::move(robot)), family_(std::move(family)) {
  if (!robot_ || !family_) throw std::invalid_argument("Env needs a robot and a task family");
}

Env::~Env() = default;

double Env::controlDt() const {
  if (!model_) throw std::logic_error("Env::controlDt before the first reset");
  return model_->opt.timestep * robot_->frameSkip();
}

const CollisionCulling& Env::collisionCulling() const {
  if (!culling_) throw std::logic_error("Env::collisionCulling before the first reset");
  return *culling_;
}

const std::vector<double>& Env::resetSampled(std::uint64_t seed) {
  Rng rng(seed);
  return reset(family_->sample(rng), seed);
}

const std::vector<double>& Env::reset(const TaskParams& params, std::uint64_t seed) {
  family_->validate(params);
  task_ = family_->makeTask(params);
  params_ = params;
  scene_ = Scene();
  task_->buildScene(scene_);
  xml_ = buildSceneMjcf(*robot_, scene_);
  auto it = cache_.find(xml_);
  if (it == cache_.end()) {
    // Bounded cache: a training run cycles through a fixed task set, so this rarely evicts.
    if (cache_.size() >= 512) cache_.clear();
    CachedModel cm;
    cm.model = loadModelFromString(xml_);
    cm.data = makeData(cm.model.get());
    mj_kinematics(cm.model.get(), cm.data.get());  // places the static geoms (a fresh mjData)
    cm.culling.bind(cm.model.get(), cm.data.get());
    it = cache_.emplace(xml_, std::move(cm)).first;
  }
  model_ = it->second.model.get();
  data_ = it->second.data.get();
  culling_ = &it->second.culling;
  robot_->bind(model_);
  task_->bind(model_);
  rng_.seed(seed);
  mj_resetData(model_, data_);
  robot_->reset(model_, data_, task_->robotStart(), rng_);
  World world{model_, data_, *robot_};
  task_->reset(world, rng_);
  // Every static geom collides in the reset's own forward pass; the culling then starts from
  // where the reset put the moving geoms. (An extra mj_kinematics would not do: it renormalises
  // the free joints' quaternions in qpos, which changes the physics that follows.)
  culling_->restoreAll(model_);
  mj_forward(model_, data_);
  culling_->restart(model_, data_, culling_margin_);
  layout_ = task_->observationLayout(*robot_);
  obs_.assign(layout_.size(), 0.0);
  step_ = 0;
  done_ = false;
  observe();
  return obs_;
}

void Env::observe() {
  World world{model_, data_, *robot_};
  task_->observe(world, obs_.data());
}

bool Env::unstable() const {
  for (int w : {mjWARN_BADQACC, mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADCTRL}) {
    if (data_->warning[w].number > 0) return true;
  }
  for (int i = 0; i < model_->nq; ++i)
    if (!std::isfinite(data_->qpos[i])) return true;
  for (int i = 0; i < model_->nv; ++i)
    if (!std::isfinite(data_->qvel[i])) return true;
  return false;
}

StepResult Env::step(const double* action, std::size_t n) {
  if (static_cast<int>(n) != robot_->actionDim()) {
    throw std::invalid_argument("action has length " + std::to_string(n) + "; robot '" +
                                robot_->name() + "' expects " +
                                std::to_string(robot_->actionDim()));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(action[i])) {
      throw std::invalid_argument("action[" + std::to_string(i) + "] is not finite");
    }
  }
  if (done_) throw std::logic_error("Env::step after the episode ended; call reset first");

  World world{model_, data_, *robot_};
  task_->beforeStep(world);
  robot_->applyAction(action, model_, data_);
  for (int w = 0; w < mjNWARNING; ++w) data_->warning[w].number = 0;
  culling_->update(model_, data_);
  for (int i = 0; i < robot_->frameSkip(); ++i) mj_step(model_, data_);
  ++step_;

  StepResult r;
  if (unstable()) {
    r.done = true;
    r.reason = "unstable";
  } else if (auto why = robot_->unhealthy(data_)) {
    r.done = true;
    r.reason = *why;
  }
  if (!r.done || r.reason != "unstable") {
    TaskStep ts = task_->afterStep(world);
    r.reward = ts.reward;
    r.success = ts.success;
    r.subtask_done = ts.subtask_done;
    r.subtasks_completed = ts.subtasks_completed;
    if (ts.done && !r.done) {
      r.done = true;
      r.reason = ts.reason;
    }
  }
  if (!r.done && step_ >= family_->horizon()) {
    r.done = true;
    r.truncated = true;
    r.reason = "timeout";
  }
  done_ = r.done;
  if (r.reason == "unstable") {
    // Never publish garbage: keep the last finite observation.
    return r;
  }
  observe();
  return r;
}

std::unique_ptr<Env> makeEnv(const std::string& robot, const ConfigReader& robot_cfg,
                             const std::string& family, const ConfigReader& family_cfg) {
  auto r = robotRegistry().create(robot, robot_cfg);
  auto f = taskFamilyRegistry().create(family, family_cfg);
  return std::make_unique<Env>(std::move(r), std::move(f));
}

}  // namespace mlps_sim
