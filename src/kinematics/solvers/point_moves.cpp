// The geometry ccd and fabrik share; formulas are in solver_internal.hpp.
#include <algorithm>
#include <cmath>

#include "solver_internal.hpp"

namespace marionette::solvers {
namespace {

// Vectors shorter than this (metres) have no direction to turn.
constexpr double kTinyLength = 1e-12;

}  // namespace

double best_angle_about(const Vec3& axis, const Vec3* x, const Vec3* y, int count) {
  double sin_sum = 0.0, cos_sum = 0.0;
  for (int l = 0; l < count; ++l) {
    const Vec3 xp = x[l] - dot(axis, x[l]) * axis;
    const Vec3 yp = y[l] - dot(axis, y[l]) * axis;
    sin_sum += dot(axis, cross(xp, yp));
    cos_sum += dot(xp, yp);
  }
  if (std::abs(sin_sum) + std::abs(cos_sum) < kTinyLength * kTinyLength) return 0.0;
  const double theta = std::atan2(sin_sum, cos_sum);
  return std::isfinite(theta) ? theta : 0.0;
}

Mat3 minimal_rotation(const Vec3& x, const Vec3& y) {
  const double nx = norm(x), ny = norm(y);
  if (!(nx > kTinyLength) || !(ny > kTinyLength)) return Mat3(1.0);
  const Vec3 a = x / nx, b = y / ny;
  const Vec3 c = cross(a, b);
  const double s = norm(c), co = dot(a, b);
  if (s > 1e-15) return rotation_about_axis(c / s, std::atan2(s, co));
  if (co > 0.0) return Mat3(1.0);
  // opposite: half a turn about any axis perpendicular to a
  const Vec3 trial = std::abs(a.x) < 0.9 ? Vec3(1, 0, 0) : Vec3(0, 1, 0);
  const Vec3 perp = cross(a, trial);
  return rotation_about_axis(perp / norm(perp), kPi);
}

Mat3 scale_rotation(const Mat3& rotation, double fraction, double max_angle) {
  Vec3 r = log_so3(rotation) * fraction;
  const double angle = norm(r);
  if (max_angle > 0.0 && angle > max_angle) r *= max_angle / angle;
  return exp_so3(r);
}

void rotate_ball_joint(const Skeleton& skeleton, Pose& pose, int joint, const Mat3& delta,
                       bool limits) {
  const int p = skeleton.parent(joint);
  const Mat3 parent = p < 0 ? Mat3(1.0) : pose.world_from_body[p].rotation;
  const int k =
      skeleton.dof_offset(joint) + (skeleton.joint_type(joint) == JointType::kFree ? 3 : 0);
  const Vec3 r(pose.q[k], pose.q[k + 1], pose.q[k + 2]);
  Vec3 next = log_so3(glm::transpose(parent) * delta * parent * exp_so3(r));
  if (!is_finite(next)) return;
  for (int a = 0; a < 3; ++a) {
    double v = next[a];
    if (limits) v = std::clamp(v, skeleton.lower(k + a), skeleton.upper(k + a));
    pose.q[k + a] = v;
  }
}

}  // namespace marionette::solvers
