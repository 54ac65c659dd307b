// The orbit camera of the posing window and the headless renderer: pure math, no OpenGL.
//
// The eye sits at `distance` from `target`, turned by `yaw` about the world z axis and raised by
// `pitch` above the horizon. At yaw = pitch = 0 it looks along +y, so world x points right and z
// up on screen (models/README.md). With f the unit view direction:
//   f = (sin(yaw) cos(pitch), cos(yaw) cos(pitch), -sin(pitch)),  eye = target - distance * f,
//   right = normalize(f x z),  up = right x f.
// Eye space is OpenGL's (x right, y up, looking down -z); clip space maps depth to [-1, 1].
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

struct OrbitCamera {
  static constexpr double kDefaultFovY = 40.0 * kPi / 180.0;   // radians, vertical
  static constexpr double kDefaultPitch = 12.0 * kPi / 180.0;  // radians: a little from above
  static constexpr double kMaxPitch = 89.0 * kPi / 180.0;      // radians: never straight down
  static constexpr double kNearFraction = 0.01;                // near plane / distance
  static constexpr double kFarFraction = 60.0;                 // far plane / distance

  double yaw = 0.0;              // radians about world z; 0 looks along +y
  double pitch = kDefaultPitch;  // radians the eye is raised above the target's horizon
  double distance = 3.0;         // metres from the eye to the target, > 0
  Vec3 target{0.0};              // the point the camera orbits and looks at, world
  double fov_y = kDefaultFovY;   // vertical field of view, radians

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

// Turns the camera about its target as if dragging the scene: moving right turns the eye to the
// left (yaw grows), moving down raises the eye (pitch grows, kept within +-kMaxPitch).
void orbit(OrbitCamera& camera, const Vec2& delta_pixels);
// Moves the target (and eye) so the point under the cursor at the target's depth follows it.
void pan(OrbitCamera& camera, const Viewport& viewport, const Vec2& delta_pixels);
// Moves the eye toward the target by kZoomStep per wheel step (negative steps move away),
// keeping distance within [min_distance, max_distance].
void zoom(OrbitCamera& camera, double wheel_steps, double min_distance, double max_distance);

// --- framing ---

// World bounds of the link shapes (and joint centres) at a pose.
Aabb posed_bounds(const Skeleton& skeleton, const Pose& pose);
// Puts the target at the centre of `bounds` and sets the distance so the whole box fits the
// viewport with `margin` (0.1 = 10% free on the tighter side), keeping yaw, pitch and fov_y.
void frame_bounds(OrbitCamera& camera, const Viewport& viewport, const Aabb& bounds,
                  double margin = 0.12);

}  // namespace marionette
