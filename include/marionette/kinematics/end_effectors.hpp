// End effectors: the points a solver comparison or a test pins when it knows nothing else about a
// character, namely the tips of its leaf links.
#pragma once

#include <vector>

#include "marionette/kinematics/skeleton.hpp"

namespace marionette {

struct EndEffector {
  int link = 0;
  Vec3 p_body{0.0};  // the tip, in the link's body frame
};

// Every leaf link (no children) that at least one moving joint carries, in link order, with its
// tip: of the points that place its shapes (a capsule's or cylinder's ends, the centre of a box,
// sphere or ellipsoid), the one farthest from the body origin; the origin for a link without
// shapes.
std::vector<EndEffector> end_effectors(const Skeleton& skeleton);

}  // namespace marionette
