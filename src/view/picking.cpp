#include "marionette/view/picking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace marionette {
namespace {

constexpr double kNoHit = std::numeric_limits<double>::infinity();
// Ray direction components below this (unitless, the direction has length 1) count as parallel to
// a slab, a cap plane or the cylinder axis.
constexpr double kParallel = 1e-12;

// Keeps the smallest t >= 0 seen so far.
void keep(double t, double& best) {
  if (t >= 0.0 && t < best) best = t;
}

// Both roots of a t^2 + 2 b t + c = 0 (a > 0), or false if there are none.
bool roots(double a, double b, double c, double& t0, double& t1) {
  const double disc = b * b - a * c;
  if (disc < 0.0) return false;
  const double s = std::sqrt(disc);
  t0 = (-b - s) / a;
  t1 = (-b + s) / a;
  return true;
}

double box_hit(const Ray& r, const Vec3& h) {
  double enter = -kNoHit, leave = kNoHit;
  for (int i = 0; i < 3; ++i) {
    if (std::abs(r.direction[i]) < kParallel) {
      if (std::abs(r.origin[i]) > h[i]) return kNoHit;  // parallel to and outside this slab
      continue;
    }
    double t0 = (-h[i] - r.origin[i]) / r.direction[i];
    double t1 = (h[i] - r.origin[i]) / r.direction[i];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    leave = std::min(leave, t1);
  }
  if (enter > leave || leave < 0.0) return kNoHit;
  return enter >= 0.0 ? enter : leave;
}

// Crossings of a sphere of radius `radius` centred at `center`; `keep_if` filters surface points.
template <class Filter>
void sphere_hits(const Ray& r, const Vec3& center, double radius, Filter keep_if, double& best) {
  const Vec3 o = r.origin - center;
  double t0, t1;
  if (!roots(dot(r.direction, r.direction), dot(o, r.direction), dot(o, o) - radius * radius, t0,
             t1))
    return;
  for (double t : {t0, t1})
    if (keep_if(r.at(t))) keep(t, best);
}

// Crossings of the side of the infinite cylinder x^2 + y^2 = radius^2 with |z| <= h.
void cylinder_side_hits(const Ray& r, double radius, double h, double& best) {
  const Vec3& o = r.origin;
  const Vec3& d = r.direction;
  const double a = d.x * d.x + d.y * d.y;
  if (a < kParallel * kParallel) return;  // along the axis: only caps or end spheres are hit
  double t0, t1;
  if (!roots(a, o.x * d.x + o.y * d.y, o.x * o.x + o.y * o.y - radius * radius, t0, t1)) return;
  for (double t : {t0, t1})
    if (std::abs(o.z + t * d.z) <= h) keep(t, best);
}

double cylinder_hit(const Ray& r, double radius, double h) {
  double best = kNoHit;
  cylinder_side_hits(r, radius, h, best);
  if (std::abs(r.direction.z) >= kParallel) {
    for (double z : {-h, h}) {
      const double t = (z - r.origin.z) / r.direction.z;
      const Vec3 p = r.at(t);
      if (p.x * p.x + p.y * p.y <= radius * radius) keep(t, best);
    }
  }
  return best;
}

double capsule_hit(const Ray& r, double radius, double h) {
  double best = kNoHit;
  cylinder_side_hits(r, radius, h, best);
  // the end caps: the halves of the end spheres beyond the segment
  sphere_hits(
      r, {0, 0, h}, radius, [h](const Vec3& p) { return p.z >= h; }, best);
  sphere_hits(
      r, {0, 0, -h}, radius, [h](const Vec3& p) { return p.z <= -h; }, best);
  return best;
}

double ellipsoid_hit(const Ray& r, const Vec3& semi_axes) {
  // scaled by 1 / semi-axes the ellipsoid is the unit sphere; t is unchanged by the scaling
  const Ray scaled{r.origin / semi_axes, r.direction / semi_axes};
  double best = kNoHit;
  sphere_hits(
      scaled, Vec3(0.0), 1.0, [](const Vec3&) { return true; }, best);
  return best;
}

}  // namespace

std::optional<double> intersect_shape(const Ray& ray_shape, ShapeType type, const Vec3& half_size) {
  double t = kNoHit;
  switch (type) {
    case ShapeType::kBox:
      t = box_hit(ray_shape, half_size);
      break;
    case ShapeType::kSphere:
      sphere_hits(
          ray_shape, Vec3(0.0), half_size.x, [](const Vec3&) { return true; }, t);
      break;
    case ShapeType::kEllipsoid:
      t = ellipsoid_hit(ray_shape, half_size);
      break;
    case ShapeType::kCylinder:
      t = cylinder_hit(ray_shape, half_size.x, half_size.z);
      break;
    case ShapeType::kCapsule:
      t = capsule_hit(ray_shape, half_size.x, half_size.z);
      break;
  }
  if (t == kNoHit) return std::nullopt;
  return t;
}

PickHit pick(const Skeleton& skeleton, const Pose& pose, const Ray& ray_world) {
  PickHit best;
  best.distance = kNoHit;
  for (int i = 0; i < skeleton.link_count(); ++i) {
    const Rigid& world_from_body = pose.world_from_body[i];
    const auto& shapes = skeleton.link(i).shapes;
    for (int k = 0; k < static_cast<int>(shapes.size()); ++k) {
      const Shape& s = shapes[k];
      const Rigid shape_from_world = (world_from_body * s.body_from_shape).inverse();
      const Ray ray_shape{shape_from_world.apply(ray_world.origin),
                          shape_from_world.apply_vector(ray_world.direction)};
      const std::optional<double> t = intersect_shape(ray_shape, s.type, s.half_size);
      if (t && *t < best.distance) {
        best.link = i;
        best.shape = k;
        best.distance = *t;
      }
    }
  }
  if (!best.hit()) return PickHit{};
  best.p_world = ray_world.at(best.distance);
  best.p_body = pose.world_from_body[best.link].inverse().apply(best.p_world);
  return best;
}

PickHit pick_pixel(const Skeleton& skeleton, const Pose& pose, const OrbitCamera& camera,
                   const Viewport& viewport, const Vec2& pixel) {
  return pick(skeleton, pose, pixel_ray(camera, viewport, pixel));
}

}  // namespace marionette
