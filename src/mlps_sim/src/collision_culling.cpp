#include "mlps_sim/collision_culling.h"

#include <cmath>

namespace mlps_sim {

namespace {

bool collides(const mjModel* m, int g) { return m->geom_contype[g] || m->geom_conaffinity[g]; }

// A body moves if it or an ancestor has a joint (weld id not the world) or is a mocap body.
bool moves(const mjModel* m, int body) {
  if (m->body_weldid[body] != 0) return true;
  for (int b = body; b != 0; b = m->body_parentid[b]) {
    if (m->body_mocapid[b] >= 0) return true;
  }
  return false;
}

// Planes and height fields are unbounded (or too big to bound usefully): never culled.
bool unbounded(const mjModel* m, int g) {
  return m->geom_type[g] == mjGEOM_PLANE || m->geom_type[g] == mjGEOM_HFIELD ||
         m->geom_rbound[g] <= 0;
}

double boxDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const Eigen::Vector2d outside = (lo - p).cwiseMax(p - hi).cwiseMax(0.0);
  return outside.norm();
}

// How far moving geom g can reach this step: its bounding sphere, its collision margin and the
// distance it may travel.
double reach(const mjModel* m, int g, double travel) {
  return m->geom_rbound[g] + m->geom_margin[g] + travel;
}

}  // namespace

void CollisionCulling::bind(mjModel* m, const mjData* d) {
  static_.clear();
  moving_.clear();
  have_last_ = false;
  for (int g = 0; g < m->ngeom; ++g) {
    if (!collides(m, g)) continue;
    if (moves(m, m->geom_bodyid[g])) {
      moving_.push_back(g);
      continue;
    }
    if (unbounded(m, g)) continue;
    StaticGeom s{g, m->geom_contype[g], m->geom_conaffinity[g], {}, {}};
    const mjtNum* pos = d->geom_xpos + 3 * g;
    const mjtNum* rot = d->geom_xmat + 9 * g;
    for (int i = 0; i < 2; ++i) {
      double half = m->geom_rbound[g];
      if (m->geom_type[g] == mjGEOM_BOX) {
        // The box's extent along world axis i: sum over its local axes of |R_ij| size_j.
        half = 0.0;
        for (int j = 0; j < 3; ++j) half += std::abs(rot[3 * i + j]) * m->geom_size[3 * g + j];
      }
      s.lo[i] = pos[i] - half - m->geom_margin[g];
      s.hi[i] = pos[i] + half + m->geom_margin[g];
    }
    static_.push_back(s);
  }
  last_xy_.assign(moving_.size(), Eigen::Vector2d::Zero());
}

void CollisionCulling::restart(mjModel* m, const mjData* d, double margin_m) {
  margin_ = margin_m;
  // A moving geom without a bounding sphere (a moving plane) could touch anything.
  for (int g : moving_) {
    if (unbounded(m, g)) margin_ = 0.0;
  }
  have_last_ = false;
  update(m, d);
}

void CollisionCulling::restoreAll(mjModel* m) const {
  for (const auto& s : static_) {
    m->geom_contype[s.id] = s.contype;
    m->geom_conaffinity[s.id] = s.conaffinity;
  }
}

void CollisionCulling::update(mjModel* m, const mjData* d) {
  if (margin_ <= 0.0 || moving_.empty()) {
    restoreAll(m);
    active_ = staticGeoms();
    return;
  }
  active_ = 0;
  // The union box of the moving geoms' reaches rejects most static geoms in one test.
  bool overran = false;
  Eigen::Vector2d lo = Eigen::Vector2d::Constant(INFINITY), hi = -lo;
  for (std::size_t k = 0; k < moving_.size(); ++k) {
    const int g = moving_[k];
    const Eigen::Vector2d xy(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1]);
    if (have_last_ && (xy - last_xy_[k]).norm() > margin_) overran = true;
    last_xy_[k] = xy;
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(reach(m, g, margin_));
    lo = lo.cwiseMin(xy - r);
    hi = hi.cwiseMax(xy + r);
  }
  have_last_ = true;
  if (overran) ++overruns_;
  for (const auto& s : static_) {
    bool near = (s.lo.array() <= hi.array()).all() && (lo.array() <= s.hi.array()).all();
    if (near) {
      near = false;
      for (std::size_t k = 0; k < moving_.size() && !near; ++k) {
        const int g = moving_[k];
        near = boxDistance(last_xy_[k], s.lo, s.hi) <= reach(m, g, margin_);
      }
    }
    m->geom_contype[s.id] = near ? s.contype : 0;
    m->geom_conaffinity[s.id] = near ? s.conaffinity : 0;
    active_ += near;
  }
}

}  // namespace mlps_sim
