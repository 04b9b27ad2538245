#include "mlps_sim/collision_culling.h"

#include <algorithm>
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

// A box aligned with the world axes (the only ones the floor plane reasons about).
bool axisAligned(const mjtNum* rot) {
  for (int i = 0; i < 9; ++i) {
    if (std::abs(rot[i] - (i % 4 == 0 ? 1.0 : 0.0)) > 1e-12) return false;
  }
  return true;
}

constexpr double kGroundTolerance = 1e-9;  // m: a face "at z = 0"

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
  ground_tiles_.clear();
  floor_boxes_ = 0;
  floor_mid_z_ = -INFINITY;
  unbounded_moving_ = false;
  have_last_ = false;
  plane_active_ = false;
  plane_steps_ = 0;
  plane_ = mj_name2id(m, mjOBJ_GEOM, kFloorPlaneGeom);
  if (plane_ >= 0) {
    plane_contype_ = m->geom_contype[plane_];
    plane_conaffinity_ = m->geom_conaffinity[plane_];
    setPlane(m, false);
  }
  for (int g = 0; g < m->ngeom; ++g) {
    if (g == plane_ || !collides(m, g)) continue;
    if (moves(m, m->geom_bodyid[g])) {
      moving_.push_back(g);
      unbounded_moving_ = unbounded_moving_ || unbounded(m, g);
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
    if (plane_ >= 0 && m->geom_type[g] == mjGEOM_BOX && axisAligned(rot)) {
      const double* size = m->geom_size + 3 * g;
      const bool top_at_0 = std::abs(pos[2] + size[2]) < kGroundTolerance;
      const bool bottom_at_0 = std::abs(pos[2] - size[2]) < kGroundTolerance;
      if (top_at_0 || bottom_at_0) {
        ground_tiles_.emplace_back(Eigen::Vector2d(pos[0] - size[0], pos[1] - size[1]),
                                   Eigen::Vector2d(pos[0] + size[0], pos[1] + size[1]));
      }
      if (top_at_0) {
        s.floor = true;
        ++floor_boxes_;
        floor_mid_z_ = std::max(floor_mid_z_, pos[2]);
      }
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
  if (plane_ >= 0) {
    m->geom_contype[plane_] = 0;
    m->geom_conaffinity[plane_] = 0;
  }
}

void CollisionCulling::setPlane(mjModel* m, bool on) {
  plane_active_ = on;
  m->geom_contype[plane_] = on ? plane_contype_ : 0;
  m->geom_conaffinity[plane_] = on ? plane_conaffinity_ : 0;
}

bool CollisionCulling::planeCovers(const mjModel* m, const mjData* d,
                                   const Eigen::AlignedBox2d& reach) const {
  if (floor_boxes_ == 0 || unbounded_moving_) return false;
  for (int g : moving_) {
    if (d->geom_xpos[3 * g + 2] - m->geom_rbound[g] <= floor_mid_z_) return false;
  }
  return isCovered(reach, ground_tiles_);
}

void CollisionCulling::update(mjModel* m, const mjData* d) {
  const bool cull = margin_ > 0.0 && !moving_.empty();
  // The union boxes of the moving geoms' reaches: the culling's (its margin) rejects most static
  // geoms in one test; the plane's always takes the default margin, so that the plane is on in
  // the same steps whether the culling is on or off.
  bool overran = false;
  Eigen::AlignedBox2d cull_reach, plane_reach;
  for (std::size_t k = 0; k < moving_.size(); ++k) {
    const int g = moving_[k];
    const Eigen::Vector2d xy(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1]);
    if (cull && have_last_ && (xy - last_xy_[k]).norm() > margin_) overran = true;
    last_xy_[k] = xy;
    const Eigen::Vector2d r = Eigen::Vector2d::Constant(reach(m, g, margin_));
    cull_reach.extend(xy - r).extend(xy + r);
    const Eigen::Vector2d rp = Eigen::Vector2d::Constant(reach(m, g, kDefaultMargin));
    plane_reach.extend(xy - rp).extend(xy + rp);
  }
  have_last_ = true;
  if (overran) ++overruns_;
  if (plane_ >= 0) {
    setPlane(m, planeCovers(m, d, plane_reach));
    plane_steps_ += plane_active_;
  }
  active_ = 0;
  for (const auto& s : static_) {
    bool on = !(plane_active_ && s.floor);
    if (on && cull) {
      on = cull_reach.intersects(Eigen::AlignedBox2d(s.lo, s.hi));
      if (on) {
        on = false;
        for (std::size_t k = 0; k < moving_.size() && !on; ++k) {
          const int g = moving_[k];
          on = boxDistance(last_xy_[k], s.lo, s.hi) <= reach(m, g, margin_);
        }
      }
    }
    m->geom_contype[s.id] = on ? s.contype : 0;
    m->geom_conaffinity[s.id] = on ? s.conaffinity : 0;
    active_ += on;
  }
}

bool isCovered(const Eigen::AlignedBox2d& area, const std::vector<Eigen::AlignedBox2d>& tiles) {
  if (area.isEmpty()) return true;
  // Cut the area along every tile edge inside it; each cell is then inside a tile or outside
  // all, which its centre tells.
  std::vector<double> xs{area.min().x(), area.max().x()}, ys{area.min().y(), area.max().y()};
  std::vector<Eigen::AlignedBox2d> near;
  for (const auto& t : tiles) {
    if (!t.intersects(area)) continue;
    near.push_back(t);
    for (double x : {t.min().x(), t.max().x()}) {
      if (x > area.min().x() && x < area.max().x()) xs.push_back(x);
    }
    for (double y : {t.min().y(), t.max().y()}) {
      if (y > area.min().y() && y < area.max().y()) ys.push_back(y);
    }
  }
  std::sort(xs.begin(), xs.end());
  std::sort(ys.begin(), ys.end());
  for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
    for (std::size_t j = 0; j + 1 < ys.size(); ++j) {
      if (xs[i + 1] <= xs[i] || ys[j + 1] <= ys[j]) continue;  // a repeated cut: no cell
      const Eigen::Vector2d centre((xs[i] + xs[i + 1]) / 2, (ys[j] + ys[j + 1]) / 2);
      bool inside = false;
      for (const auto& t : near) inside = inside || t.contains(centre);
      if (!inside) return false;
    }
  }
  return true;
}

}  // namespace mlps_sim
