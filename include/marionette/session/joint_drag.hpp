// JointDrag: one joint posed by hand with the mouse (the posing session's direct, FK posing), from
// the press to the release. It turns cursor positions into the joint's values, within its limits:
//   revolute, from its ring: the link's bone turns the way the cursor goes; with t the unit screen
//     direction the bone's tip moves in for a growing angle,
//       q = q0 + kRadiansPerPixel * dot(pixel - press, t)
//   revolute, from its limit arc (the selected joint's gizmo, joint_gizmo.hpp): the point under the
//     cursor in the arc's plane turns about the axis u, as on a dial,
//       q = q0 + the angle from (p_press - c) to (p - c) about u, unwrapped past +-pi
//   prismatic: the link slides so the point of its axis line nearest the cursor's ray follows it,
//       q = q0 + s(pixel) - s(press)
//   spherical: a trackball, each motion d turning the body about the screen axis square to d,
//       R_body' = R_parent^T Rot(w, kRadiansPerPixel |d|) R_parent R_body,  w = (d.x up + d.y
//       right)/|d|
//     (a spherical joint's arc turns about that arc's axis as a revolute one does)
//   free: the body moves in the view plane through the joint, under the cursor.
#pragma once

#include <vector>

#include "marionette/kinematics/pose.hpp"
#include "marionette/view/camera.hpp"

namespace marionette {

class JointDrag {
 public:
  // Radians per pixel of cursor motion along the bone's screen direction (half a degree).
  static constexpr double kRadiansPerPixel = 0.5 * kPi / 180.0;

  // A drag of joint `joint` from `press`; `arc` is the limit mark's index (joint_limit_marks) when
  // the press was on the selected joint's arc, -1 for its ring.
  JointDrag(const Skeleton& skeleton, const Pose& pose, const OrbitCamera& camera,
            const Viewport& viewport, int joint, const Vec2& press, int arc = -1);

  int joint() const { return joint_; }

  // The joint's values in `q` for the cursor at `pixel` (the other values untouched), clamped into
  // the limits; `pose` is the pose as the last move left it.
  void drag_to(const Skeleton& skeleton, const Pose& pose, const OrbitCamera& camera,
               const Viewport& viewport, const Vec2& pixel, std::vector<double>& q);

 private:
  int joint_ = -1;
  int dof_ = -1;  // the DOF an arc or a 1-DOF joint moves
  Vec2 press_{0.0}, last_{0.0};
  std::vector<double> q0_;   // the joint's values at the press
  Vec2 tangent_{0.0, -1.0};  // ring: the bone tip's screen direction for a growing angle
  bool arc_ = false;         // dragging the limit arc of DOF dof_
  Vec3 arc_axis_{0.0}, arc_center_{0.0}, arc_from_{0.0};  // the arc's plane, the last point on it
  double turned_ = 0.0;                                   // arc: the angle swept so far
  Vec3 slide_origin_{0.0}, slide_axis_{0.0};              // prismatic: the axis line at the press
  double slide_s0_ = 0.0;
  Vec3 press_hit_{0.0};  // free: the press's point in the view plane through the joint
};

}  // namespace marionette
