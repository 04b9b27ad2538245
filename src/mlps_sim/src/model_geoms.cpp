#include "mlps_sim/model_geoms.h"

namespace mlps_sim {

const char* toString(GeomShape shape) {
  switch (shape) {
    case GeomShape::Plane:
      return "plane";
    case GeomShape::Sphere:
      return "sphere";
    case GeomShape::Capsule:
      return "capsule";
    case GeomShape::Ellipsoid:
      return "ellipsoid";
    case GeomShape::Cylinder:
      return "cylinder";
    case GeomShape::Box:
      return "box";
    case GeomShape::Mesh:
      return "mesh";
  }
  return "box";
}

namespace {

constexpr int kVisibleGroups = 3;  // MuJoCo's viewer shows groups 0, 1 and 2 by default

bool toShape(int type, GeomShape& shape) {
  switch (type) {
    case mjGEOM_PLANE:
      shape = GeomShape::Plane;
      return true;
    case mjGEOM_SPHERE:
      shape = GeomShape::Sphere;
      return true;
    case mjGEOM_CAPSULE:
      shape = GeomShape::Capsule;
      return true;
    case mjGEOM_ELLIPSOID:
      shape = GeomShape::Ellipsoid;
      return true;
    case mjGEOM_CYLINDER:
      shape = GeomShape::Cylinder;
      return true;
    case mjGEOM_BOX:
      shape = GeomShape::Box;
      return true;
    case mjGEOM_MESH:
      shape = GeomShape::Mesh;
      return true;
    default:  // height fields, SDFs: nothing a marker draws
      return false;
  }
}

// The fields geoms and sites share, from the model arrays at index i (stride 3, 9, 4).
struct Source {
  int type, group, body, mat;
  const mjtNum *size, *xpos, *xmat;
  const float* rgba;
  const char* name;
};

bool fill(const mjModel* m, const Source& s, GeomView& g) {
  if (s.group < 0 || s.group >= kVisibleGroups || !toShape(s.type, g.shape)) return false;
  const float* rgba = s.mat >= 0 ? m->mat_rgba + 4 * s.mat : s.rgba;
  if (rgba[3] <= 0.0f) return false;
  g.rgba = Eigen::Vector4d(rgba[0], rgba[1], rgba[2], rgba[3]);
  g.size = Eigen::Vector3d(s.size[0], s.size[1], s.size[2]);
  g.pos = Eigen::Vector3d(s.xpos[0], s.xpos[1], s.xpos[2]);
  mjtNum q[4];
  mju_mat2Quat(q, s.xmat);
  g.quat = Eigen::Vector4d(q[0], q[1], q[2], q[3]);
  if (!g.pos.allFinite() || !g.quat.allFinite()) return false;
  g.body = s.body;
  const char* body = mj_id2name(m, mjOBJ_BODY, s.body);
  g.body_name = body ? body : "world";
  g.is_static = m->body_weldid[s.body] == 0;
  g.name = s.name ? s.name : "";
  return true;
}

}  // namespace

std::vector<GeomView> listGeoms(const mjModel* m, const mjData* d, bool moving_only) {
  std::vector<GeomView> out;
  if (!m || !d) return out;
  for (int i = 0; i < m->ngeom; ++i) {
    const int body = m->geom_bodyid[i];
    if (moving_only && m->body_weldid[body] == 0) continue;
    Source s{m->geom_type[i],      m->geom_group[i],     body,
             m->geom_matid[i],     m->geom_size + 3 * i, d->geom_xpos + 3 * i,
             d->geom_xmat + 9 * i, m->geom_rgba + 4 * i, mj_id2name(m, mjOBJ_GEOM, i)};
    GeomView g;
    if (!fill(m, s, g)) continue;
    if (g.name.empty()) g.name = g.body_name + "/geom" + std::to_string(i);
    g.id = i;
    g.is_site = false;
    out.push_back(std::move(g));
  }
  for (int i = 0; i < m->nsite; ++i) {
    const int body = m->site_bodyid[i];
    if (moving_only && m->body_weldid[body] == 0) continue;
    Source s{m->site_type[i],      m->site_group[i],     body,
             m->site_matid[i],     m->site_size + 3 * i, d->site_xpos + 3 * i,
             d->site_xmat + 9 * i, m->site_rgba + 4 * i, mj_id2name(m, mjOBJ_SITE, i)};
    GeomView g;
    if (!fill(m, s, g)) continue;
    if (g.name.empty()) g.name = g.body_name + "/site" + std::to_string(i);
    g.id = i;
    g.is_site = true;
    out.push_back(std::move(g));
  }
  return out;
}

}  // namespace mlps_sim
