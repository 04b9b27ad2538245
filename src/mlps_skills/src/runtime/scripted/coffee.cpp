#include "mlps_skills/runtime/scripted/coffee.h"

#include <algorithm>
#include <stdexcept>

#include "mlps_sim/families/coffee_scene.h"

namespace mlps_skills {

namespace {
constexpr double kMugCentre = 0.035;  // the mug's centre above the table (its half height)
constexpr double kReached = 0.005;    // a phase without hold ends within this of its target
constexpr int kPhaseLimit = 150;      // steps a moving phase may take before the next starts

// The coffee families' parameter ranges (config/families/coffee_*.yaml) as center +- half.
CoffeeSkillConfig defaults(CoffeeMove m) {
  CoffeeSkillConfig c;
  if (m == CoffeeMove::Push) c.center = {0.0, 0.745}, c.half_range = {0.1, 0.045};
  if (m == CoffeeMove::Pull) c.center = {0.0, 0.60}, c.half_range = {0.1, 0.05};
  if (m == CoffeeMove::Button) c.center = {0.0, 0.67}, c.half_range = {0.1, 0.09};
  return c;
}

}  // namespace

CoffeeSkill::CoffeeSkill(SkillInfo info, CoffeeMove move, CoffeeSkillConfig cfg)
    : info_(std::move(info)), move_(move), cfg_(cfg) {
  validateInfo(info_);
}

std::unique_ptr<Skill> CoffeeSkill::create(CoffeeMove move, const SkillInfo& info,
                                           const mlps_sim::ConfigReader& r) {
  CoffeeSkillConfig c = defaults(move);
  if (info.z_dim > 0) {
    c.center = mlps_sim::readVec2(r, "center", c.center);
    c.half_range = mlps_sim::readVec2(r, "half_range", c.half_range);
  }
  r.get("button_height", c.button_height, 0.0, 1.0);
  c.home = mlps_sim::readVec3(r, "home", c.home);
  r.get("carry_speed", c.carry_speed, 0.01, 1.0);
  r.get("press_speed", c.press_speed, 0.01, 1.0);
  r.get("carry_lift", c.carry_lift, 0.0, 0.1);
  r.rejectUnknownKeys();
  return std::make_unique<CoffeeSkill>(info, move, c);
}

void CoffeeSkill::bind(const mlps_sim::ObsLayout& layout) {
  hand_ = layout.entry("hand").start;
  mug_ = layout.entry("mug").start;
}

Eigen::Vector3d CoffeeSkill::read(const std::vector<double>& obs, int start) const {
  if (start < 0) throw std::logic_error("skill '" + info_.name + "' used before bind()");
  return {obs.at(start), obs.at(start + 1), obs.at(start + 2)};
}

std::vector<CoffeeSkill::Phase> CoffeeSkill::plan(const Eigen::Vector2d& t) const {
  using V = Eigen::Vector3d;
  const auto at = [](V p) { return [p](const V&, const V&, const V&) { return p; }; };
  const auto atMug = [](V off) {
    return [off](const V&, const V& m, const V&) -> V { return m + off; };
  };
  const auto stay = [](const V&, const V&, const V& s) -> V { return s; };
  // Moves the grasped mug's x, y to the goal (closed loop: the mug may slip in the grip).
  const double lift = cfg_.carry_lift;
  const auto carryTo = [t, lift](const V& h, const V& m, const V&) -> V {
    V g = h + V(t.x(), t.y(), kMugCentre) - m;
    g.z() = kMugCentre + lift;
    return g;
  };
  switch (move_) {
    case CoffeeMove::Push:
    case CoffeeMove::Pull:
      return {{atMug({0, 0, 0.08}), -1.0},
              {atMug({0, 0, 0}), -1.0},
              {stay, 1.0, 10},
              {carryTo, 1.0, 0, cfg_.carry_speed},
              {carryTo, 1.0, 1 << 20, cfg_.carry_speed}};
    case CoffeeMove::Button: {
      const V face(t.x(), t.y(), cfg_.button_height);
      // Let go of the mug and rise clear of it before going to the button's face.
      const auto rise = [](const V&, const V&, const V& s) -> V { return s + V(0, 0, 0.12); };
      return {{stay, -1.0, 5},
              {rise, -1.0},
              {at(face + V(0, -0.06, 0)), 1.0},
              {at(face + V(0, 0.06, 0)), 1.0, 1 << 20, cfg_.press_speed}};
    }
    case CoffeeMove::Reach:
      return {{atMug({0, 0, 0.12}), -1.0}, {atMug({0, 0, 0.04}), -1.0, 1 << 20}};
    case CoffeeMove::Return:
      return {{stay, -1.0, 5}, {at(cfg_.home), -1.0, 1 << 20}};
  }
  return {};
}

void CoffeeSkill::begin(const std::vector<double>& z) {
  validateZ(info_, z, false);
  Eigen::Vector2d target = cfg_.center;
  if (z.size() == 2) target += cfg_.half_range.cwiseProduct(Eigen::Vector2d(z[0], z[1]));
  phases_ = plan(target);
  phase_ = 0;
  phase_steps_ = 0;
  phase_started_ = false;
}

void CoffeeSkill::act(const std::vector<double>& obs, std::vector<double>& a) {
  const Eigen::Vector3d hand = read(obs, hand_), mug = read(obs, mug_);
  Eigen::Vector3d goal;
  for (;;) {
    const Phase& p = phases_.at(phase_);
    if (!phase_started_) {
      phase_start_ = hand;
      phase_started_ = true;
      phase_steps_ = 0;
    }
    goal = p.target(hand, mug, phase_start_);
    const bool last = phase_ + 1 == phases_.size();
    const bool done = p.hold > 0 ? phase_steps_ >= p.hold
                                 : (goal - hand).norm() < kReached || phase_steps_ >= kPhaseLimit;
    if (!done || last) break;
    ++phase_;
    phase_started_ = false;
  }
  const Phase& p = phases_[phase_];
  ++phase_steps_;
  const Eigen::Vector3d u = (100.0 * (goal - hand)).cwiseMax(-p.speed).cwiseMin(p.speed);
  a = {u.x(), u.y(), u.z(), p.grip};
}

}  // namespace mlps_skills
