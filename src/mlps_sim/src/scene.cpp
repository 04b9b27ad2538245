#include "mlps_sim/scene.h"

#include <sstream>
#include <stdexcept>

namespace mlps_sim {

const char* toString(PrimitiveKind kind) {
  switch (kind) {
    case PrimitiveKind::Floor:
      return "floor";
    case PrimitiveKind::Wall:
      return "wall";
    case PrimitiveKind::Bridge:
      return "bridge";
    case PrimitiveKind::Door:
      return "door";
    case PrimitiveKind::Coin:
      return "coin";
    case PrimitiveKind::Box:
      return "box";
    case PrimitiveKind::Goal:
      return "goal";
    case PrimitiveKind::Table:
      return "table";
    case PrimitiveKind::Machine:
      return "machine";
    case PrimitiveKind::Button:
      return "button";
    case PrimitiveKind::Mug:
      return "mug";
    case PrimitiveKind::Marker:
      return "marker";
  }
  return "unknown";
}

Primitive& Scene::add(Primitive p) {
  for (const auto& q : primitives) {
    if (q.name == p.name)
      throw std::invalid_argument("scene already has a primitive '" + p.name + "'");
  }
  primitives.push_back(std::move(p));
  return primitives.back();
}

namespace {
const char* shapeName(Shape s) {
  switch (s) {
    case Shape::Box:
      return "box";
    case Shape::Sphere:
      return "sphere";
    case Shape::Cylinder:
      return "cylinder";
    case Shape::Plane:
      return "plane";
  }
  return "box";
}
}  // namespace

namespace {
// A visual-only static primitive as a site: MuJoCo 2.2 pairs every static geom with every moving
// geom in each collision pass, even a geom that cannot collide, and sites are never paired.
std::string markerSite(const Primitive& p) {
  if (p.shape == Shape::Plane)
    throw std::invalid_argument("primitive '" + p.name + "': a visual-only plane is not supported");
  std::ostringstream os;
  os.precision(10);
  os << "<site name=\"" << p.name << "\" type=\"" << shapeName(p.shape) << "\" size=\"";
  if (p.shape == Shape::Box)
    os << p.size.x() << " " << p.size.y() << " " << p.size.z();
  else if (p.shape == Shape::Sphere)
    os << p.size.x();
  else
    os << p.size.x() << " " << p.size.y();
  os << "\" rgba=\"" << p.rgba[0] << " " << p.rgba[1] << " " << p.rgba[2] << " " << p.rgba[3]
     << "\" pos=\"" << p.pos.x() << " " << p.pos.y() << " " << p.pos.z() << "\"/>";
  return os.str();
}
}  // namespace

std::string primitiveToMjcf(const Primitive& p) {
  if (!p.collides && !p.dynamic) return markerSite(p);
  std::ostringstream os;
  os.precision(10);
  auto geom = [&](bool at_origin) {
    os << "<geom name=\"" << p.name << "\" type=\"" << shapeName(p.shape) << "\" size=\"";
    if (p.shape == Shape::Box)
      os << p.size.x() << " " << p.size.y() << " " << p.size.z();
    else if (p.shape == Shape::Sphere)
      os << p.size.x();
    else if (p.shape == Shape::Plane)
      os << p.size.x() << " " << p.size.y() << " 1";
    else
      os << p.size.x() << " " << p.size.y();
    os << "\" rgba=\"" << p.rgba[0] << " " << p.rgba[1] << " " << p.rgba[2] << " " << p.rgba[3]
       << "\" friction=\"" << p.friction << " 0.005 0.0001\"";
    if (!at_origin) os << " pos=\"" << p.pos.x() << " " << p.pos.y() << " " << p.pos.z() << "\"";
    if (!p.collides) os << " contype=\"0\" conaffinity=\"0\"";
    if (p.dynamic) os << " mass=\"" << p.mass << "\"";
    os << "/>";
  };
  if (p.dynamic) {
    os << "<body name=\"" << p.name << "\" pos=\"" << p.pos.x() << " " << p.pos.y() << " "
       << p.pos.z() << "\"><freejoint name=\"" << p.name << "_free\"/>";
    geom(true);
    os << "</body>";
  } else {
    geom(false);
  }
  return os.str();
}

}  // namespace mlps_sim
