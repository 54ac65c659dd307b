// Axis-aligned boxes: the bounds of a pose (framing), of a shape (the skin's grid).
#pragma once

#include <limits>

#include "marionette/numerics/math.hpp"

namespace marionette {

// An axis-aligned box in world coordinates; empty when lo > hi.
struct Aabb {
  Vec3 lo{std::numeric_limits<double>::infinity()};
  Vec3 hi{-std::numeric_limits<double>::infinity()};

  bool empty() const { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
  void add(const Vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void add(const Aabb& b) {
    if (b.empty()) return;
    add(b.lo);
    add(b.hi);
  }
  Vec3 center() const { return 0.5 * (lo + hi); }
};

}  // namespace marionette
