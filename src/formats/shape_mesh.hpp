// Link shapes as triangles, for writers of mesh formats (gltf_export.cpp): boxes, spheres,
// ellipsoids, cylinders and capsules in their link's body frame.
#pragma once

#include <cstdint>
#include <vector>

#include "marionette/kinematics/skeleton.hpp"

namespace marionette {

// Facets around a round shape (and half as many from pole to pole).
constexpr int kShapeSegments = 24;

struct ShapeTriangles {
  std::vector<Vec3> positions;         // body frame
  std::vector<Vec3> normals;           // unit
  std::vector<std::uint32_t> indices;  // counter-clockwise seen from outside
};

// Appends the triangles of `shape` (body_from_shape and half_size derived, as Skeleton::create
// leaves them) to `out`.
void append_shape_triangles(const Shape& shape, ShapeTriangles& out);

}  // namespace marionette
