#include "mlps_sim/families/coffee_task.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mlps_sim/families/metaworld_reward.h"

namespace mlps_sim {

namespace mw = metaworld;

MugToGoal::MugToGoal(std::string kind, const Eigen::Vector3d& goal, const CoffeeSceneConfig& cfg)
    : kind_(std::move(kind)), goal_(goal), cfg_(cfg) {}

double MugToGoal::scaledDistance(const Eigen::Vector3d& mug, const Eigen::Vector3d& goal) {
  return ((mug - goal).array() * Eigen::Array3d(2.0, 2.0, 1.0)).matrix().norm();
}

void MugToGoal::begin(const CoffeeState& s) {
  mug_init_ = s.mug;
  hand_init_ = s.hand;
}

double MugToGoal::step(const CoffeeState& s, bool& success) {
  const double scaled = scaledDistance(s.mug, goal_);
  const double in_place = mw::tolerance(scaled, 0.0, 0.05, scaledDistance(mug_init_, goal_));
  mw::CagingInput c;
  c.left_pad = s.left_pad;
  c.right_pad = s.right_pad;
  c.tcp = s.hand;
  c.tcp_init = hand_init_;
  c.obj = s.mug;
  c.obj_init = mug_init_;
  c.grip_effort = s.grip_effort;
  const double grasp = mw::gripperCaging(c);
  double r = mw::hamacher(grasp, in_place);
  // MetaWorld's "tcp_opened > 0" is true for any gap; ours is 0 only when fully closed.
  if ((s.mug - s.hand).norm() < 0.04 && s.opening > 0.0) r += 1.0 + 5.0 * in_place;
  if (scaled < 0.05) r = 10.0;
  success = (s.mug - goal_).norm() <= cfg_.mug_success;
  return r;
}

void PressButton::begin(const CoffeeState& s) {
  rest_ = s.button - Eigen::Vector3d(0.0, s.button_depth, 0.0);
  hand_init_ = s.hand;
}

double PressButton::step(const CoffeeState& s, bool& success) {
  const double to_button = (s.button - s.hand).norm();
  const double near = mw::tolerance(to_button, 0.0, 0.05, (rest_ - hand_init_).norm());
  const double pressed =
      mw::tolerance(std::abs(cfg_.button_travel - s.button_depth), 0.0, 0.005, cfg_.button_travel);
  const double closed = std::clamp(1.0 - s.opening, 0.0, 1.0);
  double r = 2.0 * mw::hamacher(closed, near);
  if (to_button <= 0.05) r += 8.0 * pressed;
  success = s.button_depth >= cfg_.press_threshold &&
            (!mug_at_ || (s.mug - *mug_at_).norm() <= cfg_.mug_success);
  return r;
}

HandToTarget::HandToTarget(std::string kind, const CoffeeSceneConfig& cfg)
    : kind_(std::move(kind)), cfg_(cfg) {
  if (kind_ != "reach" && kind_ != "return") throw std::invalid_argument("HandToTarget: " + kind_);
}

Eigen::Vector3d HandToTarget::target(const CoffeeState& s) const {
  return kind_ == "reach" ? s.mug : cfg_.hand_home;
}

void HandToTarget::begin(const CoffeeState& s) { init_dist_ = (s.hand - target(s)).norm(); }

double HandToTarget::step(const CoffeeState& s, bool& success) {
  const double d = (s.hand - target(s)).norm();
  success = d <= cfg_.hand_success;
  return 10.0 * mw::tolerance(d, 0.0, cfg_.hand_success, init_dist_);
}

std::unique_ptr<CoffeeSubtask> makeCoffeeSubtask(const std::string& kind,
                                                 const Eigen::Vector3d& goal,
                                                 const CoffeeSceneConfig& cfg) {
  if (kind == "push" || kind == "pull") return std::make_unique<MugToGoal>(kind, goal, cfg);
  if (kind == "button") return std::make_unique<PressButton>(cfg);
  if (kind == "reach" || kind == "return") return std::make_unique<HandToTarget>(kind, cfg);
  throw std::invalid_argument("unknown coffee subtask '" + kind +
                              "'; valid: push, pull, button, reach, return");
}

CoffeeReward readCoffeeReward(const ConfigReader& r, CoffeeReward def) {
  std::string v = def == CoffeeReward::Dense    ? "dense"
                  : def == CoffeeReward::Sparse ? "sparse"
                                                : "dense_and_sparse";
  r.getChoice("reward", v, {"dense", "sparse", "dense_and_sparse"});
  return v == "dense"    ? CoffeeReward::Dense
         : v == "sparse" ? CoffeeReward::Sparse
                         : CoffeeReward::DenseAndSparse;
}

CoffeeTask::CoffeeTask(CoffeeTaskSpec spec, std::vector<std::unique_ptr<CoffeeSubtask>> subtasks)
    : spec_(std::move(spec)), subtasks_(std::move(subtasks)) {
  if (subtasks_.empty()) throw std::invalid_argument("a coffee task needs at least one subtask");
  for (const auto& s : subtasks_) {
    if (s->kind() == "button" && !spec_.geometry.machine) {
      throw std::invalid_argument("coffee task '" + spec_.family + "': button without a machine");
    }
  }
}

void CoffeeTask::buildScene(Scene& scene) const {
  buildCoffeeScene(spec_.scene, spec_.geometry, scene);
}

ObsLayout CoffeeTask::observationLayout(const Robot& robot) const {
  (void)robot;
  ObsLayout l;
  l.add("hand", 3);
  l.add("grip", 1);
  l.add("mug", 3);
  l.add("mug_quat", 4);
  if (spec_.observe_goal) l.add("goal", 3);
  if (spec_.observe_button) l.add("button", 3);
  if (!spec_.subtask_labels.empty())
    l.add("subtask", static_cast<int>(spec_.subtask_labels.size()));
  if (spec_.observe_progress) l.add("subtasks_done", 1);
  return l;
}

void CoffeeTask::bind(const mjModel* model) {
  binding_.bind(model, spec_.geometry.machine.has_value());
}

void CoffeeTask::reset(World& world, Rng& rng) {
  std::uniform_real_distribution<double> ux(spec_.mug_x[0], spec_.mug_x[1]);
  std::uniform_real_distribution<double> uy(spec_.mug_y[0], spec_.mug_y[1]);
  // Rejection sampling. Where the start box leaves only a sliver far enough from keep_away
  // (a pull whose spout is drawn next to its goal), the box corner farthest from it is taken.
  auto far_enough = [&] {
    return !spec_.keep_away || (mug_start_ - *spec_.keep_away).norm() >= spec_.min_separation;
  };
  for (int i = 0; i < 1000; ++i) {
    mug_start_ = {ux(rng), uy(rng)};
    if (far_enough()) break;
  }
  if (!far_enough()) {
    const Eigen::Vector2d& k = *spec_.keep_away;
    mug_start_ = {
        k.x() - spec_.mug_x[0] > spec_.mug_x[1] - k.x() ? spec_.mug_x[0] : spec_.mug_x[1],
        k.y() - spec_.mug_y[0] > spec_.mug_y[1] - k.y() ? spec_.mug_y[0] : spec_.mug_y[1]};
  }
  binding_.placeMug(spec_.scene, world.data, mug_start_);
  Eigen::Vector3d hand = spec_.scene.hand_home;
  if (spec_.hand_start == HandStart::AboveMug) {
    hand = {mug_start_.x(), mug_start_.y(), spec_.scene.mug_half_height + spec_.scene.above_mug};
  } else if (spec_.hand_start == HandStart::RandomBox) {
    for (int i = 0; i < 3; ++i) {
      hand[i] = std::uniform_real_distribution<double>(spec_.hand_low[i], spec_.hand_high[i])(rng);
    }
  }
  if (spec_.near_mug.fraction > 0.0 &&
      std::uniform_real_distribution<double>(0.0, 1.0)(rng) < spec_.near_mug.fraction) {
    const NearMugStart& n = spec_.near_mug;
    std::uniform_real_distribution<double> off(-n.offset, n.offset);
    const double dx = off(rng), dy = off(rng);
    const double dz = std::uniform_real_distribution<double>(n.height[0], n.height[1])(rng);
    hand = {mug_start_.x() + dx, mug_start_.y() + dy, spec_.scene.mug_half_height + dz};
  }
  const GripperRobot* g = CoffeeBinding::gripper(world.robot);
  if (g) g->place(world.model, world.data, hand);
  mj_kinematics(world.model, world.data);
  if (g && spec_.hold_mug.fraction > 0.0 &&
      std::uniform_real_distribution<double>(0.0, 1.0)(rng) < spec_.hold_mug.fraction)
    graspMug(world, *g, rng);
  current_ = 0;
  completed_ = 0;
  subtasks_[0]->begin(binding_.read(world));
}

void CoffeeTask::graspMug(World& world, const GripperRobot& g, Rng& rng) {
  // The hand at the mug's centre, then the fingers closed on it for a few control steps
  // (the push's scripted grasp takes 10), so the episode starts with the mug in the grip.
  const Eigen::Vector3d at(mug_start_.x(), mug_start_.y(), spec_.scene.mug_half_height);
  g.place(world.model, world.data, at);
  auto run = [&](const double* action, int steps) {
    for (int t = 0; t < steps; ++t) {
      g.applyAction(action, world.model, world.data);
      for (int i = 0; i < g.frameSkip(); ++i) mj_step(world.model, world.data);
    }
  };
  const double close[4] = {0.0, 0.0, 0.0, 1.0};
  run(close, 15);
  const Eigen::Vector2d& lift = spec_.hold_mug.lift;
  if (lift[1] > 0.0) {
    // Up at most half speed (0.5 cm per step) until the hand is that much higher, then a few
    // steps at rest with the mug held.
    const double height = std::uniform_real_distribution<double>(lift[0], lift[1])(rng);
    mj_kinematics(world.model, world.data);
    const double target = binding_.read(world).hand.z() + height;
    for (int t = 0; t < 60; ++t) {
      const double dz = target - binding_.read(world).hand.z();
      if (dz <= 0.001) break;
      const double up[4] = {0.0, 0.0, std::min(0.5, 100.0 * dz), 1.0};
      run(up, 1);
      mj_kinematics(world.model, world.data);  // positions of the state after the step
    }
    run(close, 5);
  }
  mj_kinematics(world.model, world.data);
}

bool CoffeeTask::mugTipped(const CoffeeState& s) const {
  if (spec_.max_mug_tilt_deg <= 0.0) return false;
  // The mug's axis in the world: the z column of its rotation, whose z component for a unit
  // quaternion (w, x, y, z) is 1 - 2 (x^2 + y^2) = cos(tilt).
  const Eigen::Vector4d& q = s.mug_quat;
  const double cos_tilt = 1.0 - 2.0 * (q[1] * q[1] + q[2] * q[2]);
  return cos_tilt < std::cos(spec_.max_mug_tilt_deg * M_PI / 180.0);
}

TaskStep CoffeeTask::afterStep(World& world) {
  TaskStep ts;
  const CoffeeState s = binding_.read(world);
  bool success = false;
  const double dense = subtasks_[current_]->step(s, success);
  double sparse = 0.0;
  const int n = static_cast<int>(subtasks_.size());
  // A mug off the table ends every episode (nothing can be done after it), whatever else; so
  // does a tipped mug where the task checks it.
  const char* lost = s.mug.z() < -0.05 ? "mug_off_table" : mugTipped(s) ? "mug_tipped" : nullptr;
  const bool mug_lost = lost != nullptr;
  if (n == 1 && !spec_.end_on_success) {
    ts.success = success && !mug_lost;
    ts.reward = dense;
    if (mug_lost) ts.done = true, ts.reason = lost;
    return ts;
  }
  if (success) {
    ++completed_;
    ts.subtask_done = true;
    sparse += spec_.subtask_bonus;
    if (completed_ == n) {
      sparse += spec_.final_bonus;
      ts.done = ts.success = true;
      ts.reason = "success";
    } else {
      ++current_;
      subtasks_[current_]->begin(s);
    }
  }
  if (!ts.done && mug_lost) {
    ts.done = true;
    ts.reason = lost;
  }
  ts.subtasks_completed = completed_;
  switch (spec_.reward) {
    case CoffeeReward::Dense:
      ts.reward = dense;
      break;
    case CoffeeReward::Sparse:
      ts.reward = sparse;
      break;
    case CoffeeReward::DenseAndSparse:
      ts.reward = dense + sparse;
      break;
  }
  return ts;
}

void CoffeeTask::observe(const World& world, double* out) const {
  const CoffeeState s = binding_.read(world);
  int k = 0;
  for (int i = 0; i < 3; ++i) out[k++] = s.hand[i];
  out[k++] = s.opening;
  for (int i = 0; i < 3; ++i) out[k++] = s.mug[i];
  for (int i = 0; i < 4; ++i) out[k++] = s.mug_quat[i];
  const int cur = std::min(current_, static_cast<int>(subtasks_.size()) - 1);
  if (spec_.observe_goal) {
    Eigen::Vector3d g = subtasks_[cur]->goal().value_or(Eigen::Vector3d::Zero());
    for (int i = 0; i < 3; ++i) out[k++] = g[i];
  }
  if (spec_.observe_button) {
    for (int i = 0; i < 3; ++i) out[k++] = s.button[i];
  }
  for (const auto& label : spec_.subtask_labels)
    out[k++] = label == subtasks_[cur]->kind() ? 1.0 : 0.0;
  if (spec_.observe_progress) out[k++] = completed_;
}

}  // namespace mlps_sim

namespace mlps_sim {

CoffeeFamily::CoffeeFamily(std::string name, const ConfigReader& r, int default_horizon,
                           bool single)
    : name_(std::move(name)),
      horizon_(default_horizon),
      scene_(readCoffeeSceneConfig(r.child("scene"))) {
  r.get("horizon", horizon_, 1, 1000000);
  if (single) r.get("end_on_success", end_on_success_);
  max_mug_tilt_deg_ = single ? 0.0 : 45.0;
  r.get("max_mug_tilt_deg", max_mug_tilt_deg_, 0.0, 179.0);
}

HoldMugStart readHoldMugStart(const ConfigReader& r) {
  HoldMugStart h;
  r.get("hold_mug_fraction", h.fraction, 0.0, 1.0);
  h.lift = readRange(r, "hold_mug_lift", h.lift, 0.0, 0.1);
  return h;
}

NearMugStart readNearMugStart(const ConfigReader& r) {
  NearMugStart n;
  r.get("near_mug_fraction", n.fraction, 0.0, 1.0);
  // Above the mug's top (half height 3.5 cm over its centre) with the open fingers clear of it.
  n.height = readRange(r, "near_mug_height", n.height, 0.03, 0.2);
  r.get("near_mug_offset", n.offset, 0.0, 0.05);
  return n;
}

CoffeeTaskSpec CoffeeFamily::baseSpec() const {
  CoffeeTaskSpec s;
  s.family = name_;
  s.scene = scene_;
  s.end_on_success = end_on_success_;
  s.max_mug_tilt_deg = max_mug_tilt_deg_;
  return s;
}

}  // namespace mlps_sim
