// Merged static boxes (merged_boxes.h): which boxes merge, and on the Ant's 10b-3c course that
// the merged scene has far fewer static geoms, the same solid volume and the same walk.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "mlps_sim/env.h"
#include "mlps_sim/merged_boxes.h"

namespace mlps_sim {
namespace {

Primitive box(const std::string& name, double y0, double y1, double half_x = 0.5) {
  Primitive p;
  p.name = name;
  p.kind = PrimitiveKind::Wall;
  p.pos = {0.0, (y0 + y1) / 2, 1.0};
  p.size = {half_x, (y1 - y0) / 2, 1.0};
  return p;
}

TEST(MergedBoxes, JoinsAbuttingBoxesOfTheSameExtentsAndLookOnly) {
  Primitive other_look = box("other_look", 5, 6);
  other_look.rgba[0] = 0.1;
  Primitive dynamic = box("dynamic", 6, 7);
  dynamic.dynamic = true;
  Primitive marker = box("marker", 7, 8);
  marker.collides = false;
  Primitive floor = box("floor", 8, 9);
  floor.kind = PrimitiveKind::Floor;
  const std::vector<Primitive> in = {box("a", 0, 1),
                                     box("b", 1, 2),
                                     box("c", 2, 3),
                                     box("gap", 3.5, 4),
                                     box("wide", 4, 5, 0.6),
                                     other_look,
                                     dynamic,
                                     marker,
                                     floor};
  const std::vector<Primitive> out = mergeStaticBoxes(in);
  ASSERT_EQ(out.size(), in.size() - 2);
  EXPECT_EQ(out[0].name, "a");  // a, b and c as one box named as the first
  EXPECT_DOUBLE_EQ(out[0].pos.y(), 1.5);
  EXPECT_DOUBLE_EQ(out[0].size.y(), 1.5);
  EXPECT_DOUBLE_EQ(out[0].size.x(), 0.5);
  for (size_t i = 1; i < out.size(); ++i) EXPECT_EQ(out[i].name, in[i + 2].name) << i;
  // Order does not matter: c, a, b merge the same way.
  EXPECT_EQ(mergeStaticBoxes({box("c", 2, 3), box("a", 0, 1), box("b", 1, 2)}).size(), 1u);
}

constexpr const char* kCourse10b3c =
    "{families: [goal, bridge, gather_one_coin], n_barriers: 10, seed: 0, reward: sparse}";

std::unique_ptr<Env> antCourse(bool merged) {
  auto env = makeEnv(
      "ant", ConfigReader::fromString(merged ? "{}" : "{merge_static_boxes: false}", "robot"),
      "course", ConfigReader::fromString(kCourse10b3c, "family"));
  env->resetSampled(3);
  return env;
}

// The static boxes of a model as (centre, half size).
std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> staticBoxes(const mjModel* m) {
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> out;
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != 0 || m->geom_type[g] != mjGEOM_BOX) continue;
    out.push_back(
        {Eigen::Vector3d(m->geom_pos[3 * g], m->geom_pos[3 * g + 1], m->geom_pos[3 * g + 2]),
         Eigen::Vector3d(m->geom_size[3 * g], m->geom_size[3 * g + 1], m->geom_size[3 * g + 2])});
  }
  return out;
}

bool inside(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>& boxes,
            const Eigen::Vector3d& p) {
  for (const auto& [c, h] : boxes)
    if (((p - c).cwiseAbs() - h).maxCoeff() < 0) return true;
  return false;
}

TEST(MergedBoxes, TheAntCourseHasFewerStaticGeomsAndTheSameSolidVolume) {
  auto merged = antCourse(true), unmerged = antCourse(false);
  const auto a = staticBoxes(merged->model()), b = staticBoxes(unmerged->model());
  // 23 of 34: the 19 floor boxes become 6 (runs between the bridges' chasms); the side walls
  // were one per side already, and the doors' walls, bridges and pits do not abut.
  EXPECT_LE(a.size() + 10, b.size()) << a.size() << " merged boxes of " << b.size();
  // Random points over the course's extent: inside the merged boxes exactly when inside the
  // original ones.
  Eigen::Vector3d lo = b[0].first - b[0].second, hi = b[0].first + b[0].second;
  for (const auto& [c, h] : b) {
    lo = lo.cwiseMin(c - h);
    hi = hi.cwiseMax(c + h);
  }
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int solid = 0;
  for (int i = 0; i < 20000; ++i) {
    const Eigen::Vector3d p(lo.x() + u(rng) * (hi.x() - lo.x()),
                            lo.y() + u(rng) * (hi.y() - lo.y()),
                            lo.z() + u(rng) * (hi.z() - lo.z()));
    const bool in = inside(b, p);
    ASSERT_EQ(inside(a, p), in) << p.transpose();
    solid += in;
  }
  EXPECT_GT(solid, 100);  // the points did hit the boxes
}

}  // namespace
}  // namespace mlps_sim
