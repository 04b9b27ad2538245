#include "mlps_sim/families/box.h"

#include <cmath>

#include "mlps_sim/mujoco_handles.h"

namespace mlps_sim {

BoxConfig readBoxConfig(const ConfigReader& r, const CorridorConfig& corridor) {
  BoxConfig c;
  r.get("midlane", c.midlane, 1.0, 100.0);
  r.get("length", c.length, 2.0, 200.0);
  r.get("gap_length", c.gap_length, 0.2, 20.0);
  r.get("gap_depth", c.gap_depth, 0.1, 10.0);
  r.get("passage_width", c.passage_width, 0.5, 2 * corridor.half_width);
  r.get("chute_start", c.chute_start, 0.0, 200.0);
  r.get("box_width", c.box_width, 0.1, 20.0);
  r.get("box_length", c.box_length, 0.1, 20.0);
  r.get("box_height", c.box_height, 0.1, 10.0);
  r.get("box_x", c.box_x, -corridor.half_width, corridor.half_width);
  r.get("box_y", c.box_y, 0.0, 200.0);
  r.get("box_mass", c.box_mass, 0.01, 1000.0);
  r.get("box_friction", c.box_friction, 0.0, 10.0);
  r.get("box_bonus", c.box_bonus, 0.0, 1000.0);
  r.get("goal_bonus", c.goal_bonus, 0.0, 1000.0);
  if (c.box_width > c.passage_width) {
    r.fail("box_width", std::to_string(c.box_width), "must fit the passage (<= passage_width)");
  }
  if (c.box_length > c.gap_length) {
    r.fail("box_length", std::to_string(c.box_length), "must fit the gap (<= gap_length)");
  }
  const double gap0 = c.midlane - c.gap_length / 2;
  if (c.box_y + c.box_length / 2 >= gap0 || c.box_y - c.box_length / 2 <= 0.0) {
    r.fail("box_y", std::to_string(c.box_y),
           "the box must start between the barrier start (0) and the gap (midlane - gap_length/2)");
  }
  if (c.chute_start >= gap0) {
    r.fail("chute_start", std::to_string(c.chute_start),
           "must be below the gap (midlane - gap_length/2)");
  }
  if (c.box_y + c.box_length / 2 > c.chute_start &&
      std::abs(c.box_x) + c.box_width / 2 > c.passage_width / 2) {
    r.fail("box_x", std::to_string(c.box_x),
           "a box reaching into the chute (box_y + box_length/2 > chute_start) must fit inside it "
           "(|box_x| + box_width/2 <= passage_width/2)");
  }
  if (c.midlane + c.gap_length / 2 >= c.length) {
    r.fail("length", std::to_string(c.length), "must exceed midlane + gap_length/2");
  }
  return c;
}

BoxBarrier::BoxBarrier(BoxConfig cfg, CorridorConfig corridor) : cfg_(cfg), corridor_(corridor) {}

void BoxBarrier::buildScene(double y0, const std::string& prefix, Scene& scene) const {
  const double w = corridor_.half_width, p = cfg_.passage_width / 2;
  const double g0 = y0 + cfg_.midlane - cfg_.gap_length / 2;
  const double g1 = y0 + cfg_.midlane + cfg_.gap_length / 2;
  scene.add(corridor::floorBox(prefix + "floor_near", -w, w, y0, g0));
  scene.add(corridor::floorBox(prefix + "floor_far", -w, w, g1, y0 + cfg_.length));
  const double c0 = y0 + cfg_.chute_start;
  scene.add(corridor::wallBox(prefix + "wall_left", corridor_, -w, -p, c0, g1));
  scene.add(corridor::wallBox(prefix + "wall_right", corridor_, p, w, c0, g1));
  Primitive bottom = corridor::floorBox(prefix + "gap_bottom", -p, p, g0, g1);
  bottom.pos.z() = -cfg_.gap_depth - 0.25;
  bottom.rgba = {0.15, 0.15, 0.18, 1.0};
  scene.add(bottom);
  Primitive box;
  box.name = prefix + "box";
  box.kind = PrimitiveKind::Box;
  box.shape = Shape::Box;
  box.pos = {cfg_.box_x, y0 + cfg_.box_y, cfg_.box_height / 2};
  box.size = {cfg_.box_width / 2, cfg_.box_length / 2, cfg_.box_height / 2};
  box.rgba = {0.75, 0.5, 0.2, 1.0};
  box.dynamic = true;
  box.mass = cfg_.box_mass;
  box.friction = cfg_.box_friction;
  scene.add(box);
  scene.add(corridor::marker(prefix + "goal", PrimitiveKind::Goal, {0.0, y0 + cfg_.length, 0.05},
                             corridor_.goal_radius, {0.1, 0.9, 0.2, 0.4}));
}

void BoxBarrier::bind(const mjModel* m, const std::string& prefix) {
  const int j = requireId(m, mjOBJ_JOINT, prefix + "box_free");
  qpos_ = m->jnt_qposadr[j];
  qvel_ = m->jnt_dofadr[j];
}

void BoxBarrier::reset(World& world, double origin_y) {
  origin_y_ = origin_y;
  double* q = world.data->qpos + qpos_;
  q[0] = cfg_.box_x;
  q[1] = origin_y + cfg_.box_y;
  q[2] = cfg_.box_height / 2;
  q[3] = 1.0;
  q[4] = q[5] = q[6] = 0.0;
  for (int i = 0; i < 6; ++i) world.data->qvel[qvel_ + i] = 0.0;
  box_placed_ = false;
}

Eigen::Vector3d BoxBarrier::boxLocal(const mjData* d) const {
  const double* q = d->qpos + qpos_;
  return {q[0], q[1] - origin_y_, q[2]};
}

bool BoxBarrier::boxInGap(const mjData* d) const {
  const Eigen::Vector3d b = boxLocal(d);
  // Dropped below the floor (its centre rests at box_height/2 - gap_depth when in).
  return std::abs(b.y() - cfg_.midlane) <= cfg_.gap_length / 2 &&
         std::abs(b.x()) <= cfg_.passage_width / 2 && b.z() < 0.0;
}

void BoxBarrier::begin(const Eigen::Vector2d&) {
  // Distances are taken at the first step: the box pose is only known with mjData.
  prev_robot_box_ = prev_box_gap_ = prev_goal_ = std::nan("");
}

double BoxBarrier::step(const World& world, const Eigen::Vector2d& local, bool& passed) {
  const Eigen::Vector3d b = boxLocal(world.data);
  double r = 0.0;
  auto progress = [&r](double& prev, double d) {
    if (!std::isnan(prev)) r += prev - d;
    prev = d;
  };
  if (!box_placed_) {
    // Shaping: get to the box, and move the box toward the gap.
    progress(prev_robot_box_, (local - b.head<2>()).norm());
    progress(prev_box_gap_, (b.head<2>() - Eigen::Vector2d(0.0, cfg_.midlane)).norm());
    if (boxInGap(world.data)) {
      box_placed_ = true;
      r += cfg_.box_bonus;
    }
    return r;
  }
  const double d = (local - Eigen::Vector2d(0.0, cfg_.length)).norm();
  progress(prev_goal_, d);
  if (d <= corridor_.goal_radius) {
    r += cfg_.goal_bonus;
    passed = true;
  }
  return r;
}

BoxFamily::BoxFamily(BoxConfig cfg, CorridorConfig corridor, int horizon)
    : cfg_(cfg), corridor_(corridor), horizon_(horizon) {}

std::unique_ptr<TaskFamily> BoxFamily::create(const ConfigReader& r) {
  CorridorConfig corridor = readCorridorConfig(r.child("corridor"));
  BoxConfig cfg = readBoxConfig(r, corridor);
  int horizon = 500;
  r.get("horizon", horizon, 1, 1000000);
  r.rejectUnknownKeys();
  return std::make_unique<BoxFamily>(cfg, corridor, horizon);
}

std::unique_ptr<Task> BoxFamily::makeTask(const TaskParams&) const {
  std::vector<std::unique_ptr<Barrier>> b;
  b.push_back(std::make_unique<BoxBarrier>(cfg_, corridor_));
  return std::make_unique<CorridorTask>(std::move(b), corridor_, CorridorReward::Dense);
}

}  // namespace mlps_sim
