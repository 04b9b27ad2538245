// Fewer static geoms for MuJoCo 2.2, which tests every static geom against every moving geom in
// each collision pass (even a culled one, whose collisions are off: collision_culling.h): static
// boxes that abut along one axis and share the other two extents and every property become one
// box covering both. The surface is the same (the seam between them disappears); only the MJCF
// gets the merged list, so rviz markers and the families still see every primitive.
#pragma once

#include <vector>

#include "mlps_sim/scene.h"

namespace mlps_sim {

// The primitives with every mergeable run of static colliding boxes replaced by one box (named
// as the first of the run), the others unchanged and in their order.
std::vector<Primitive> mergeStaticBoxes(const std::vector<Primitive>& primitives);

}  // namespace mlps_sim
