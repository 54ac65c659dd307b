// Link shapes as triangles (shape_mesh.hpp). Round shapes are grids in (longitude, latitude):
// a capsule is a sphere split at its equator and stretched along z, an ellipsoid a unit sphere
// scaled by its semi-axes (normals by the inverse scale), a cylinder a tube with two caps.
#include "shape_mesh.hpp"

#include <array>
#include <cmath>

namespace marionette {
namespace {

// Adds a vertex placed by body_from_shape; returns its index.
std::uint32_t vertex(ShapeTriangles& out, const Rigid& body_from_shape, const Vec3& p,
                     const Vec3& n) {
  out.positions.push_back(body_from_shape.apply(p));
  const double length = norm(n);
  out.normals.push_back(body_from_shape.rotation * (length > 0.0 ? n / length : Vec3(0, 0, 1)));
  return static_cast<std::uint32_t>(out.positions.size() - 1);
}

void quad(ShapeTriangles& out, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  // a b c d counter-clockwise seen from outside
  out.indices.insert(out.indices.end(), {a, b, c, a, c, d});
}

void box(const Shape& s, ShapeTriangles& out) {
  const Vec3& h = s.half_size;
  for (int axis = 0; axis < 3; ++axis) {
    for (const double sign : {-1.0, 1.0}) {
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      Vec3 n(0.0);
      n[axis] = sign;
      std::array<std::uint32_t, 4> corner{};
      const double us[4] = {-1, 1, 1, -1}, vs[4] = {-1, -1, 1, 1};
      for (int k = 0; k < 4; ++k) {
        Vec3 p(0.0);
        p[axis] = sign * h[axis];
        p[u] = us[k] * h[u];
        p[v] = vs[k] * sign * h[v];  // reversed on the negative face, so both wind outwards
        corner[static_cast<std::size_t>(k)] = vertex(out, s.body_from_shape, p, n);
      }
      quad(out, corner[0], corner[1], corner[2], corner[3]);
    }
  }
}

// A sphere of radius r scaled by `scale`, its upper half moved up by `lift` and its lower half
// down by it (a capsule's hemispheres and the tube between them).
void round(const Shape& s, const Vec3& scale, double lift, ShapeTriangles& out) {
  const int around = kShapeSegments, rows = kShapeSegments / 2;
  const std::uint32_t first = static_cast<std::uint32_t>(out.positions.size());
  for (int row = 0; row <= rows + (lift > 0.0 ? 1 : 0); ++row) {
    // with a lift the equator ring is repeated, once for each half
    const int latitude_row = lift > 0.0 && row > rows / 2 ? row - 1 : row;
    const double phi = kPi * (static_cast<double>(latitude_row) / rows - 0.5);
    const double z_shift = lift > 0.0 ? (row > rows / 2 ? lift : -lift) : 0.0;
    for (int k = 0; k <= around; ++k) {
      const double theta = 2.0 * kPi * k / around;
      const Vec3 unit(std::cos(phi) * std::cos(theta), std::cos(phi) * std::sin(theta),
                      std::sin(phi));
      vertex(out, s.body_from_shape, scale * unit + Vec3(0, 0, z_shift), unit / scale);
    }
  }
  const int ring_count = rows + 1 + (lift > 0.0 ? 1 : 0);
  for (int row = 0; row + 1 < ring_count; ++row)
    for (int k = 0; k < around; ++k) {
      const std::uint32_t a = first + static_cast<std::uint32_t>(row * (around + 1) + k);
      const std::uint32_t b = a + 1, c = a + static_cast<std::uint32_t>(around + 1) + 1,
                          d = a + static_cast<std::uint32_t>(around + 1);
      quad(out, a, b, c, d);
    }
}

void cylinder(const Shape& s, ShapeTriangles& out) {
  const double r = s.half_size.x, h = s.half_size.z;
  const int around = kShapeSegments;
  const std::uint32_t first = static_cast<std::uint32_t>(out.positions.size());
  for (int k = 0; k <= around; ++k) {
    const double theta = 2.0 * kPi * k / around;
    const Vec3 radial(std::cos(theta), std::sin(theta), 0.0);
    vertex(out, s.body_from_shape, r * radial + Vec3(0, 0, -h), radial);
    vertex(out, s.body_from_shape, r * radial + Vec3(0, 0, h), radial);
  }
  for (int k = 0; k < around; ++k) {
    const std::uint32_t a = first + static_cast<std::uint32_t>(2 * k);
    quad(out, a, a + 2, a + 3, a + 1);
  }
  // the caps: fans around their centres
  for (const double sign : {-1.0, 1.0}) {
    const Vec3 n(0, 0, sign);
    const std::uint32_t centre = vertex(out, s.body_from_shape, Vec3(0, 0, sign * h), n);
    const std::uint32_t ring = static_cast<std::uint32_t>(out.positions.size());
    for (int k = 0; k <= around; ++k) {
      const double theta = 2.0 * kPi * k / around;
      vertex(out, s.body_from_shape, Vec3(r * std::cos(theta), r * std::sin(theta), sign * h), n);
    }
    for (int k = 0; k < around; ++k) {
      const std::uint32_t a = ring + static_cast<std::uint32_t>(k);
      if (sign > 0)
        out.indices.insert(out.indices.end(), {centre, a, a + 1});
      else
        out.indices.insert(out.indices.end(), {centre, a + 1, a});
    }
  }
}

}  // namespace

void append_shape_triangles(const Shape& shape, ShapeTriangles& out) {
  switch (shape.type) {
    case ShapeType::kBox:
      box(shape, out);
      break;
    case ShapeType::kSphere:
    case ShapeType::kEllipsoid:
      round(shape, shape.half_size, 0.0, out);
      break;
    case ShapeType::kCylinder:
      cylinder(shape, out);
      break;
    case ShapeType::kCapsule:
      round(shape, Vec3(shape.half_size.x), shape.half_size.z, out);
      break;
  }
}

}  // namespace marionette
