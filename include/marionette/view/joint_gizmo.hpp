// The joints as the posing view shows and grabs them: their rings on screen, the selected joint's
// limit gizmo (an arc per rotational DOF with its range and current value, a segment for a
// slide), and which joints sit at a limit. Pure math, no GL: the renderer's overlay pass draws
// what these functions describe and the posing session's mouse grabs the same shapes.
//
// A rotational DOF's arc lies in the plane through the joint centre square to its world axis u.
// Angles are measured about u (right-handed) from the arc's zero direction: the link's bone
// direction (toward its children's joints, else its centre of mass) turned back by the current
// value, so the needle at `value` points along the bone. A spherical joint's three arcs turn about
// its parent's x, y and z axes by the rotation vector's components (exact for a rotation about
// one of them, a guide otherwise).
#pragma once

#include <vector>

#include "marionette/kinematics/pose.hpp"
#include "marionette/view/camera.hpp"

namespace marionette {

// One DOF's limit mark.
struct JointLimitMark {
  int dof = -1;
  bool rotation = true;      // an arc; false: a segment along `axis` (a slide)
  Vec3 center{0.0};          // the joint centre (a slide: where it is at value 0), world
  Vec3 axis{0.0, 0.0, 1.0};  // unit, world
  Vec3 zero{1.0, 0.0, 0.0};  // arcs: unit, square to axis, the direction at value 0
  double radius = 0.0;       // arcs: world radius (kLimitArcRadius pixels at the joint's depth)
  double lower = 0.0, upper = 0.0;  // the range, finite (a full turn for an unlimited angle)
  bool limited = false;
  double value = 0.0;

  // The arc's point at angle `a` (arcs only).
  Vec3 arc_point(double a) const;
};

// The joints with a ring: every joint that is not fixed.
bool has_ring(const Skeleton& skeleton, int joint);

// The unit world direction of joint `joint`'s link, from the joint toward its children's joints
// (their mean), else toward its centre of mass; a direction square to the joint's axis when
// those coincide with the joint.
Vec3 bone_direction(const Skeleton& skeleton, const Pose& pose, int joint);

// The marks of joint `joint`'s DOF (none for a fixed joint; a free joint's three rotations).
std::vector<JointLimitMark> joint_limit_marks(const Skeleton& skeleton, const Pose& pose,
                                              const OrbitCamera& camera, const Viewport& viewport,
                                              int joint);

// Whether any DOF of the joint sits within kAtLimit of a finite limit.
bool joint_at_limit(const Skeleton& skeleton, const std::vector<double>& q, int joint);
// How close to a limit counts as at it: radians for angles, metres for slides.
inline constexpr double kAtLimit = 1e-3;

// The joint whose ring is nearest `pixel`, within `radius` pixels, or -1.
int joint_near_pixel(const Skeleton& skeleton, const Pose& pose, const OrbitCamera& camera,
                     const Viewport& viewport, const Vec2& pixel, double radius);

// The arc of `marks` that a press at `pixel` grabs (within kLimitArcGrabHalfWidth pixels of it,
// seen well enough: not edge-on), or -1.
int arc_near_pixel(const std::vector<JointLimitMark>& marks, const OrbitCamera& camera,
                   const Viewport& viewport, const Vec2& pixel);

}  // namespace marionette
