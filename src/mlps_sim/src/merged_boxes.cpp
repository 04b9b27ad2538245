#include "mlps_sim/merged_boxes.h"

#include <cmath>

namespace mlps_sim {

namespace {

constexpr double kTolerance = 1e-9;  // m: faces this close count as touching

bool mergeable(const Primitive& p) { return p.shape == Shape::Box && p.collides && !p.dynamic; }

bool near(double a, double b) { return std::abs(a - b) <= kTolerance; }

// Same kind and look and friction: the merged box stands for both in every respect.
bool sameProperties(const Primitive& a, const Primitive& b) {
  return a.kind == b.kind && a.rgba == b.rgba && a.friction == b.friction;
}

// The axis along which a and b abut (a's upper face on b's lower one, or the reverse) with equal
// extents on the other two axes; -1 if none.
int abuttingAxis(const Primitive& a, const Primitive& b) {
  for (int axis = 0; axis < 3; ++axis) {
    bool others_equal = true;
    for (int k = 0; k < 3; ++k) {
      if (k != axis && (!near(a.pos[k], b.pos[k]) || !near(a.size[k], b.size[k])))
        others_equal = false;
    }
    if (!others_equal) continue;
    const double a_hi = a.pos[axis] + a.size[axis], b_lo = b.pos[axis] - b.size[axis];
    const double b_hi = b.pos[axis] + b.size[axis], a_lo = a.pos[axis] - a.size[axis];
    if (near(a_hi, b_lo) || near(b_hi, a_lo)) return axis;
  }
  return -1;
}

void absorb(Primitive& into, const Primitive& other, int axis) {
  const double lo = std::min(into.pos[axis] - into.size[axis], other.pos[axis] - other.size[axis]);
  const double hi = std::max(into.pos[axis] + into.size[axis], other.pos[axis] + other.size[axis]);
  into.pos[axis] = (lo + hi) / 2;
  into.size[axis] = (hi - lo) / 2;
}

}  // namespace

std::vector<Primitive> mergeStaticBoxes(const std::vector<Primitive>& primitives) {
  std::vector<Primitive> out = primitives;
  std::vector<bool> gone(out.size(), false);
  // Greedy until nothing changes: a merged box may abut a third one.
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t i = 0; i < out.size(); ++i) {
      if (gone[i] || !mergeable(out[i])) continue;
      for (size_t j = i + 1; j < out.size(); ++j) {
        if (gone[j] || !mergeable(out[j]) || !sameProperties(out[i], out[j])) continue;
        const int axis = abuttingAxis(out[i], out[j]);
        if (axis < 0) continue;
        absorb(out[i], out[j], axis);
        gone[j] = changed = true;
      }
    }
  }
  std::vector<Primitive> kept;
  for (size_t i = 0; i < out.size(); ++i)
    if (!gone[i]) kept.push_back(out[i]);
  return kept;
}

}  // namespace mlps_sim
