#include "marionette/view/camera.hpp"

#include <algorithm>
#include <cmath>

namespace marionette {
namespace {

// Factor applied to the distance per wheel step toward the target.
constexpr double kZoomStep = 0.88;
// Smallest framed half-extent, metres: a point-sized model still gets a usable view.
constexpr double kMinFramedExtent = 1e-3;

// Half extents along the world axes of a shape with rotation r (world_from_shape) and the given
// half sizes: exact for every primitive type.
Vec3 world_half_extents(const Mat3& r, ShapeType type, const Vec3& h) {
  Vec3 e(0.0);
  for (int i = 0; i < 3; ++i) {
    // row i of r: how much each shape axis moves world axis i (glm is column-major: r[col][row])
    const Vec3 row(r[0][i], r[1][i], r[2][i]);
    switch (type) {
      case ShapeType::kBox:
        e[i] = std::abs(row.x) * h.x + std::abs(row.y) * h.y + std::abs(row.z) * h.z;
        break;
      case ShapeType::kSphere:
        e[i] = h.x;
        break;
      case ShapeType::kEllipsoid:
        e[i] = std::sqrt(row.x * row.x * h.x * h.x + row.y * row.y * h.y * h.y +
                         row.z * row.z * h.z * h.z);
        break;
      case ShapeType::kCylinder:
        // the end discs: radius times the sine between the axis and world axis i
        e[i] = std::abs(row.z) * h.z + h.x * std::sqrt(std::max(0.0, 1.0 - row.z * row.z));
        break;
      case ShapeType::kCapsule:
        e[i] = std::abs(row.z) * h.z + h.x;
        break;
    }
  }
  return e;
}

}  // namespace

Vec3 OrbitCamera::forward() const {
  return {std::sin(yaw) * std::cos(pitch), std::cos(yaw) * std::cos(pitch), -std::sin(pitch)};
}

Vec3 OrbitCamera::right() const {
  // f x z normalised; |pitch| < 90 degrees keeps it well defined
  return {std::cos(yaw), -std::sin(yaw), 0.0};
}

Vec3 OrbitCamera::up() const {
  return cross(right(), forward());
}

Vec3 OrbitCamera::eye() const {
  return target - distance * forward();
}

Mat4 view_matrix(const OrbitCamera& camera) {
  const Vec3 f = camera.forward(), r = camera.right(), u = camera.up(), e = camera.eye();
  Mat4 m(1.0);
  // rows of the rotation are right, up, -forward (column-major: m[col][row])
  for (int c = 0; c < 3; ++c) {
    m[c][0] = r[c];
    m[c][1] = u[c];
    m[c][2] = -f[c];
  }
  m[3][0] = -dot(r, e);
  m[3][1] = -dot(u, e);
  m[3][2] = dot(f, e);
  return m;
}

Mat4 projection_matrix(const OrbitCamera& camera, const Viewport& viewport) {
  const double f = 1.0 / std::tan(0.5 * camera.fov_y);
  const double n = camera.near_clip(), fa = camera.far_clip();
  Mat4 m(0.0);
  m[0][0] = f / viewport.aspect();
  m[1][1] = f;
  // the shifted lens: ndc = projected + shift (clip w = -z_eye)
  m[2][0] = -camera.shift.x;
  m[2][1] = -camera.shift.y;
  m[2][2] = (fa + n) / (n - fa);
  m[2][3] = -1.0;
  m[3][2] = 2.0 * fa * n / (n - fa);
  return m;
}

Ray pixel_ray(const OrbitCamera& camera, const Viewport& viewport, const Vec2& pixel) {
  const double t = std::tan(0.5 * camera.fov_y);
  const double ndc_x = 2.0 * pixel.x / viewport.width - 1.0 - camera.shift.x;
  const double ndc_y = 1.0 - 2.0 * pixel.y / viewport.height - camera.shift.y;
  const Vec3 d = camera.forward() + camera.right() * (ndc_x * t * viewport.aspect()) +
                 camera.up() * (ndc_y * t);
  return {camera.eye(), d / norm(d)};
}

Projection world_to_pixel(const OrbitCamera& camera, const Viewport& viewport,
                          const Vec3& p_world) {
  const Vec3 v = p_world - camera.eye();
  Projection p;
  p.depth = dot(v, camera.forward());
  p.in_front = p.depth > camera.near_clip();
  if (!(p.depth > 0.0)) return p;
  const double t = std::tan(0.5 * camera.fov_y);
  const double ndc_x = dot(v, camera.right()) / (p.depth * t * viewport.aspect()) + camera.shift.x;
  const double ndc_y = dot(v, camera.up()) / (p.depth * t) + camera.shift.y;
  p.pixel = {0.5 * (ndc_x + 1.0) * viewport.width, 0.5 * (1.0 - ndc_y) * viewport.height};
  return p;
}

double world_per_pixel(const OrbitCamera& camera, const Viewport& viewport, double depth) {
  return 2.0 * depth * std::tan(0.5 * camera.fov_y) / viewport.height;
}

bool intersect_plane(const Ray& ray, const Vec3& point, const Vec3& normal, Vec3& hit) {
  const double denom = dot(ray.direction, normal);
  if (std::abs(denom) < 1e-12) return false;
  const double t = dot(point - ray.origin, normal) / denom;
  if (!(t >= 0.0)) return false;
  hit = ray.at(t);
  return true;
}

void orbit(OrbitCamera& camera, const Vec2& delta_pixels, double min_pitch) {
  camera.yaw = std::remainder(camera.yaw + delta_pixels.x * kOrbitRadiansPerPixel, 2.0 * kPi);
  const double lowest = std::clamp(min_pitch, -OrbitCamera::kMaxPitch, OrbitCamera::kMaxPitch);
  const double pitch = camera.pitch + delta_pixels.y * kOrbitRadiansPerPixel;
  // a camera already below the lowest pitch may rise but not sink further
  camera.pitch = std::clamp(pitch, std::min(lowest, camera.pitch), OrbitCamera::kMaxPitch);
}

double floor_pitch(const OrbitCamera& camera) {
  // eye.z = target.z + distance sin(pitch) >= clearance * distance
  const double s = (OrbitCamera::kFloorClearance * camera.distance - camera.target.z) /
                   std::max(camera.distance, 1e-12);
  return std::clamp(std::asin(std::clamp(s, -1.0, 1.0)), -OrbitCamera::kMaxPitch,
                    OrbitCamera::kMaxPitch);
}

bool keep_eye_above_floor(OrbitCamera& camera) {
  const double lowest = floor_pitch(camera);
  if (!(camera.pitch < lowest)) return false;
  camera.pitch = lowest;
  return true;
}

void pan(OrbitCamera& camera, const Viewport& viewport, const Vec2& delta_pixels) {
  const double s = world_per_pixel(camera, viewport, camera.distance);
  camera.target += s * (delta_pixels.y * camera.up() - delta_pixels.x * camera.right());
}

void zoom(OrbitCamera& camera, double wheel_steps, double min_distance, double max_distance) {
  camera.distance =
      std::clamp(camera.distance * std::pow(kZoomStep, wheel_steps), min_distance, max_distance);
}

Aabb posed_bounds(const Skeleton& skeleton, const Pose& pose) {
  Aabb box;
  for (int i = 0; i < skeleton.link_count(); ++i) {
    const Rigid& world_from_body = pose.world_from_body[i];
    box.add(world_from_body.translation);
    for (const Shape& s : skeleton.link(i).shapes) {
      const Rigid world_from_shape = world_from_body * s.body_from_shape;
      const Vec3 e = world_half_extents(world_from_shape.rotation, s.type, s.half_size);
      box.add(world_from_shape.translation - e);
      box.add(world_from_shape.translation + e);
    }
  }
  return box;
}

void frame_bounds(OrbitCamera& camera, const Viewport& viewport, const Aabb& bounds,
                  double margin) {
  const Vec2 shift = camera.shift;
  const Vec2 at(0.5 * (shift.x + 1.0) * viewport.width, 0.5 * (1.0 - shift.y) * viewport.height);
  frame_bounds_in(camera, viewport,
                  {at.x - 0.5 * viewport.width, at.y - 0.5 * viewport.height,
                   static_cast<double>(viewport.width), static_cast<double>(viewport.height)},
                  bounds, margin);
}

Vec2 shift_to_pixel(const Viewport& viewport, const Vec2& p) {
  return {2.0 * p.x / std::max(viewport.width, 1) - 1.0,
          1.0 - 2.0 * p.y / std::max(viewport.height, 1)};
}

void frame_bounds_in(OrbitCamera& camera, const Viewport& viewport, const PixelRect& region,
                     const Aabb& bounds, double margin) {
  if (bounds.empty() || region.empty()) return;
  camera.target = bounds.center();
  camera.shift = shift_to_pixel(viewport, region.center());
  const Vec3 f = camera.forward(), r = camera.right(), u = camera.up();
  // the region's half extents as tangents of the view angle, shrunk by the margin
  const double ty =
      std::tan(0.5 * camera.fov_y) * (1.0 - margin) * region.height / std::max(viewport.height, 1);
  const double tx = std::tan(0.5 * camera.fov_y) * viewport.aspect() * (1.0 - margin) *
                    region.width / std::max(viewport.width, 1);
  // the smallest distance at which every corner of the box is inside the (shrunk) frustum:
  // a corner at (x, y, z) in (right, up, forward) from the target needs |x| <= (d + z) tx
  double d = kMinFramedExtent / ty;
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner((c & 1) ? bounds.hi.x : bounds.lo.x, (c & 2) ? bounds.hi.y : bounds.lo.y,
                      (c & 4) ? bounds.hi.z : bounds.lo.z);
    const Vec3 v = corner - camera.target;
    const double z = dot(v, f);
    d = std::max({d, std::abs(dot(v, r)) / tx - z, std::abs(dot(v, u)) / ty - z});
  }
  camera.distance = d;
}

PixelRect projected_bounds(const OrbitCamera& camera, const Viewport& viewport, const Aabb& box) {
  if (box.empty()) return {};
  Vec2 lo(1e300), hi(-1e300);
  for (int c = 0; c < 8; ++c) {
    const Vec3 corner((c & 1) ? box.hi.x : box.lo.x, (c & 2) ? box.hi.y : box.lo.y,
                      (c & 4) ? box.hi.z : box.lo.z);
    const Projection p = world_to_pixel(camera, viewport, corner);
    if (!p.in_front) return {};
    lo = glm::min(lo, p.pixel);
    hi = glm::max(hi, p.pixel);
  }
  return {lo.x, lo.y, hi.x - lo.x, hi.y - lo.y};
}

}  // namespace marionette
