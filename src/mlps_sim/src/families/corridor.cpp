#include "mlps_sim/families/corridor.h"

#include <sstream>
#include <stdexcept>

namespace mlps_sim {

CorridorConfig readCorridorConfig(const ConfigReader& r) {
  CorridorConfig c;
  r.get("half_width", c.half_width, 2.0, 100.0);
  r.get("wall_height", c.wall_height, 0.1, 10.0);
  r.get("wall_thickness", c.wall_thickness, 0.01, 2.0);
  r.get("goal_radius", c.goal_radius, 0.05, 10.0);
  r.get("fall_z", c.fall_z, -10.0, 0.0);
  r.get("pit_depth", c.pit_depth, 0.5, 50.0);
  r.get("start_pad", c.start_pad, 1.0, 50.0);
  r.rejectUnknownKeys();
  return c;
}

namespace corridor {

void readRange(const ConfigReader& r, const std::string& key, std::vector<double>& value,
               double limit_lo, double limit_hi) {
  std::vector<double> v = value;
  r.get(key, v);
  if (v.size() != 2 || !(v[0] <= v[1]) || v[0] < limit_lo || v[1] > limit_hi) {
    std::ostringstream given, allowed;
    given << "[";
    for (size_t i = 0; i < v.size(); ++i) given << (i ? ", " : "") << v[i];
    given << "]";
    allowed << "allowed: [lo, hi] with " << limit_lo << " <= lo <= hi <= " << limit_hi;
    r.fail(key, given.str(), allowed.str());
  }
  value = v;
}

Primitive floorBox(const std::string& name, double x0, double x1, double y0, double y1) {
  Primitive p;
  p.name = name;
  p.kind = PrimitiveKind::Floor;
  p.pos = {(x0 + x1) / 2, (y0 + y1) / 2, -0.25};
  p.size = {(x1 - x0) / 2, (y1 - y0) / 2, 0.25};
  p.rgba = {0.35, 0.4, 0.45, 1.0};
  return p;
}

Primitive wallBox(const std::string& name, const CorridorConfig& cfg, double x0, double x1,
                  double y0, double y1) {
  Primitive p;
  p.name = name;
  p.kind = PrimitiveKind::Wall;
  p.pos = {(x0 + x1) / 2, (y0 + y1) / 2, cfg.wall_height / 2};
  p.size = {(x1 - x0) / 2, (y1 - y0) / 2, cfg.wall_height / 2};
  p.rgba = {0.7, 0.7, 0.72, 1.0};
  return p;
}

Primitive marker(const std::string& name, PrimitiveKind kind, const Eigen::Vector3d& pos,
                 double radius, const Eigen::Vector4d& rgba) {
  Primitive p;
  p.name = name;
  p.kind = kind;
  p.shape = Shape::Sphere;
  p.pos = pos;
  p.size = {radius, radius, radius};
  p.rgba = rgba;
  p.collides = false;
  return p;
}

void addSideWalls(const std::string& prefix, const CorridorConfig& cfg, double y0, double y1,
                  Scene& scene) {
  const double w = cfg.half_width, t = cfg.wall_thickness;
  scene.add(wallBox(prefix + "side_left", cfg, -w - 2 * t, -w, y0, y1));
  scene.add(wallBox(prefix + "side_right", cfg, w, w + 2 * t, y0, y1));
}

void addPit(const std::string& name, const CorridorConfig& cfg, double x0, double x1, double y0,
            double y1, Scene& scene) {
  Primitive p = floorBox(name, x0, x1, y0, y1);
  p.pos.z() = -cfg.pit_depth - 0.25;
  p.rgba = {0.15, 0.15, 0.18, 1.0};
  scene.add(p);
}

}  // namespace corridor

CorridorTask::CorridorTask(std::vector<std::unique_ptr<Barrier>> barriers, CorridorConfig cfg,
                           CorridorReward mode, CourseRewards rewards)
    : barriers_(std::move(barriers)), cfg_(cfg), mode_(mode), rewards_(rewards) {
  if (barriers_.empty()) throw std::invalid_argument("a corridor task needs at least one barrier");
  double y = 0.0;
  for (const auto& b : barriers_) {
    origins_.push_back(y);
    y += b->length();
  }
}

std::vector<std::unique_ptr<Barrier>> CorridorTask::releaseBarriers() {
  auto out = std::move(barriers_);
  barriers_.clear();
  origins_.clear();
  return out;
}

std::vector<SubtaskSegment> CorridorTask::subtaskSegments() const {
  std::vector<SubtaskSegment> out;
  for (int i = 0; i < subtaskCount(); ++i) {
    out.push_back(
        {origins_.at(i), origins_.at(i) + barriers_.at(i)->length(), barriers_.at(i)->family()});
  }
  return out;
}

void CorridorTask::buildScene(Scene& scene) const {
  const double w = cfg_.half_width, t = cfg_.wall_thickness;
  const double end = origins_.back() + barriers_.back()->length();
  // Start pad and back wall, end pad and end wall.
  scene.add(corridor::floorBox("start_pad", -w, w, -cfg_.start_pad, 0.0));
  scene.add(corridor::wallBox("back_wall", cfg_, -w - 2 * t, w + 2 * t, -cfg_.start_pad - 2 * t,
                              -cfg_.start_pad));
  scene.add(corridor::floorBox("end_pad", -w, w, end, end + cfg_.start_pad));
  scene.add(corridor::wallBox("end_wall", cfg_, -w - 2 * t, w + 2 * t, end + cfg_.start_pad,
                              end + cfg_.start_pad + 2 * t));
  // One pair of side walls along the whole corridor: every static geom is a collision candidate
  // for every robot geom (MuJoCo's bounding-sphere filter passes long walls), so fewer is faster.
  corridor::addSideWalls("", cfg_, -cfg_.start_pad, end + cfg_.start_pad, scene);
  for (size_t i = 0; i < barriers_.size(); ++i) {
    barriers_[i]->buildScene(origins_[i], prefix(static_cast<int>(i)), scene);
  }
  scene.add(corridor::marker("final_goal", PrimitiveKind::Goal, {0.0, end, 0.05}, cfg_.goal_radius,
                             {0.1, 0.9, 0.2, 0.5}));
}

ObsLayout CorridorTask::observationLayout(const Robot& robot) const {
  ObsLayout l;
  l.add("x", 1);
  l.add("y", 1);  // relative to the current barrier's midlane
  l.add("proprio", robot.proprioDim());
  l.add("coins", 1);
  l.add("y_course", 1);  // absolute y along the course
  l.add("barriers", 1);  // barriers passed so far
  return l;
}

void CorridorTask::bind(const mjModel* model) {
  for (size_t i = 0; i < barriers_.size(); ++i)
    barriers_[i]->bind(model, prefix(static_cast<int>(i)));
}

Eigen::Vector2d CorridorTask::local(const World& world) const {
  Eigen::Vector3d p = world.robot.basePosition(world.data);
  return {p.x(), p.y() - origins_[current_]};
}

void CorridorTask::reset(World& world, Rng&) {
  current_ = 0;
  completed_ = 0;
  for (size_t i = 0; i < barriers_.size(); ++i) barriers_[i]->reset(world, origins_[i]);
  mj_kinematics(world.model, world.data);
  barriers_[0]->begin(local(world));
}

void CorridorTask::beforeStep(World& world) {
  if (current_ < static_cast<int>(barriers_.size()))
    barriers_[current_]->beforeStep(world, local(world));
}

TaskStep CorridorTask::afterStep(World& world) {
  TaskStep ts;
  const int n = static_cast<int>(barriers_.size());
  bool passed = false;
  double dense = barriers_[current_]->step(world, local(world), passed);
  double sparse = 0.0;
  if (passed) {
    ++completed_;
    ts.subtask_done = true;
    sparse += rewards_.per_barrier;
    if (completed_ == n) {
      sparse += rewards_.final_goal;
      ts.done = true;
      ts.success = true;
      ts.reason = "success";
    } else {
      ++current_;
      barriers_[current_]->begin(local(world));
    }
  }
  if (!ts.done && world.robot.basePosition(world.data).z() < cfg_.fall_z) {
    ts.done = true;
    ts.reason = "fell";
  }
  ts.subtasks_completed = completed_;
  switch (mode_) {
    case CorridorReward::Dense:
      ts.reward = dense;
      break;
    case CorridorReward::Sparse:
      ts.reward = sparse;
      break;
    case CorridorReward::DenseAndSparse:
      ts.reward = dense + sparse;
      break;
  }
  return ts;
}

void CorridorTask::observe(const World& world, double* out) const {
  Eigen::Vector3d p = world.robot.basePosition(world.data);
  const int i = std::min(current_, static_cast<int>(barriers_.size()) - 1);
  out[0] = p.x();
  out[1] = p.y() - origins_[i] - barriers_[i]->midlane();
  world.robot.proprio(world.data, out + 2);
  const int k = 2 + world.robot.proprioDim();
  out[k] = barriers_[i]->coinsGathered();
  out[k + 1] = p.y();
  out[k + 2] = completed_;
}

}  // namespace mlps_sim
