// The orbit camera of the posing window and the headless renderer: pure math, no OpenGL.
//
// The eye sits at `distance` from `target`, turned by `yaw` about the world z axis and raised by
// `pitch` above the horizon. At yaw = pitch = 0 it looks along +y, so world x points right and z
// up on screen (models/README.md). With f the unit view direction:
//   f = (sin(yaw) cos(pitch), cos(yaw) cos(pitch), -sin(pitch)),  eye = target - distance * f,
//   right = normalize(f x z),  up = right x f.
// Eye space is OpenGL's (x right, y up, looking down -z); clip space maps depth to [-1, 1].
//
// The lens may be shifted (`shift`, normalised device coordinates): the target then appears at
// ndc = shift instead of the centre, so the character can be framed in the part of the window a
// panel leaves free and still be orbited about its own centre. With s the shift and t =
// tan(fov_y / 2), a point at (x, y, z) along (right, up, forward) from the eye lands at
//   ndc = (x / (z t aspect), y / (z t)) + s.
//
// Pixels: (x, y) from the top-left corner of the viewport, y down, continuous (the centre of the
// pixel in column i, row j is (i + 0.5, j + 0.5)), as window systems report the cursor. Images
// written by the renderer are stored top row first, so pixel (x, y) is row floor(y).
#pragma once

#include <glm/vec2.hpp>

#include "marionette/kinematics/pose.hpp"
#include "marionette/numerics/aabb.hpp"

namespace marionette {

using Vec2 = glm::dvec2;

// A half-line: origin + t * direction for t >= 0, direction of unit length.
struct Ray {
  Vec3 origin{0.0};
  Vec3 direction{0.0, 1.0, 0.0};

  Vec3 at(double t) const { return origin + t * direction; }
};

// Size of the image the camera projects onto, pixels.
struct Viewport {
  int width = 800;
  int height = 600;

  double aspect() const { return height > 0 ? static_cast<double>(width) / height : 1.0; }
};

// A rectangle of the viewport, pixels from its top-left corner (y down).
struct PixelRect {
  double x = 0.0, y = 0.0, width = 0.0, height = 0.0;

  bool empty() const { return !(width > 0.0) || !(height > 0.0); }
  double area() const { return empty() ? 0.0 : width * height; }
  Vec2 center() const { return {x + 0.5 * width, y + 0.5 * height}; }
  // Whether the two overlap in a region of positive area.
  bool overlaps(const PixelRect& o) const {
    return !empty() && !o.empty() && x < o.x + o.width && o.x < x + width && y < o.y + o.height &&
           o.y < y + height;
  }
  bool operator==(const PixelRect&) const = default;
};

// The whole viewport as a rectangle.
inline PixelRect whole_viewport(const Viewport& v) {
  return {0.0, 0.0, static_cast<double>(v.width), static_cast<double>(v.height)};
}

struct OrbitCamera {
  static constexpr double kDefaultFovY = 40.0 * kPi / 180.0;   // radians, vertical
  static constexpr double kDefaultPitch = 12.0 * kPi / 180.0;  // radians: a little from above
  static constexpr double kMaxPitch = 89.0 * kPi / 180.0;      // radians: never straight down
  // The eye stays at least this fraction of its distance above the floor (z = 0) when kept there.
  static constexpr double kFloorClearance = 0.02;
  static constexpr double kNearFraction = 0.01;  // near plane / distance
  static constexpr double kFarFraction = 60.0;   // far plane / distance

  double yaw = 0.0;              // radians about world z; 0 looks along +y
  double pitch = kDefaultPitch;  // radians the eye is raised above the target's horizon
  double distance = 3.0;         // metres from the eye to the target, > 0
  Vec3 target{0.0};              // the point the camera orbits and looks at, world
  double fov_y = kDefaultFovY;   // vertical field of view, radians
  Vec2 shift{0.0};               // where the target appears, normalised device coordinates

  Vec3 forward() const;  // unit view direction f, world
  Vec3 right() const;    // unit, world; points right on screen
  Vec3 up() const;       // unit, world; points up on screen
  Vec3 eye() const;      // the eye position, world
  double near_clip() const { return kNearFraction * distance; }
  double far_clip() const { return kFarFraction * distance; }
};

// world -> eye (OpenGL eye space).
Mat4 view_matrix(const OrbitCamera& camera);
// eye -> clip, perspective with the camera's fov_y, the viewport's aspect and its clip planes.
Mat4 projection_matrix(const OrbitCamera& camera, const Viewport& viewport);

// The ray from the eye through pixel (x, y).
Ray pixel_ray(const OrbitCamera& camera, const Viewport& viewport, const Vec2& pixel);

// Where a world point lands on the viewport.
struct Projection {
  Vec2 pixel{0.0};        // continuous pixel coordinates, see the top of this file
  double depth = 0.0;     // distance in front of the eye along the view direction, metres
  bool in_front = false;  // false if the point is behind the near plane (pixel is then meaningless)
};
Projection world_to_pixel(const OrbitCamera& camera, const Viewport& viewport, const Vec3& p_world);

// World length of one pixel at `depth` metres in front of the eye (pixels are square).
double world_per_pixel(const OrbitCamera& camera, const Viewport& viewport, double depth);

// Where `ray` meets the plane through `point` with normal `normal`; false if it runs parallel to
// the plane or meets it behind its origin.
bool intersect_plane(const Ray& ray, const Vec3& point, const Vec3& normal, Vec3& hit);

// --- view control, from mouse motion in pixels ---

// Orbit speed, radians of yaw or pitch per pixel of mouse motion (a quarter of a degree).
inline constexpr double kOrbitRadiansPerPixel = 0.25 * kPi / 180.0;

// Turns the camera about its target as if dragging the scene: moving right turns the eye to the
// left (yaw grows), moving down raises the eye (pitch grows, kept within [min_pitch, kMaxPitch]).
void orbit(OrbitCamera& camera, const Vec2& delta_pixels,
           double min_pitch = -OrbitCamera::kMaxPitch);
// The lowest pitch that keeps the eye kFloorClearance x distance above the floor (z = 0), within
// +-kMaxPitch.
double floor_pitch(const OrbitCamera& camera);
// Raises the pitch to floor_pitch() if it is below; true if it changed.
bool keep_eye_above_floor(OrbitCamera& camera);
// Moves the target (and eye) so the point under the cursor at the target's depth follows it.
void pan(OrbitCamera& camera, const Viewport& viewport, const Vec2& delta_pixels);
// Moves the eye toward the target by kZoomStep per wheel step (negative steps move away),
// keeping distance within [min_distance, max_distance].
void zoom(OrbitCamera& camera, double wheel_steps, double min_distance, double max_distance);

// --- framing ---

// World bounds of the link shapes (and joint centres) at a pose.
Aabb posed_bounds(const Skeleton& skeleton, const Pose& pose);
// Puts the target at the centre of `bounds` and sets the distance so the whole box fits the
// viewport with `margin` (0.1 = 10% free on the tighter side), keeping yaw, pitch, fov_y and the
// shift.
void frame_bounds(OrbitCamera& camera, const Viewport& viewport, const Aabb& bounds,
                  double margin = 0.12);
// The same within `region` of the viewport: the lens shifted so the target appears at the
// region's centre, the distance such that the box's projection fits the region with `margin`.
void frame_bounds_in(OrbitCamera& camera, const Viewport& viewport, const PixelRect& region,
                     const Aabb& bounds, double margin = 0.12);
// The lens shift that puts the target at pixel `p`.
Vec2 shift_to_pixel(const Viewport& viewport, const Vec2& p);
// The bounding rectangle, pixels, of the projected corners of `box`; empty if a corner is behind
// the near plane.
PixelRect projected_bounds(const OrbitCamera& camera, const Viewport& viewport, const Aabb& box);

}  // namespace marionette
