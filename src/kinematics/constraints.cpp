// IK constraints' errors, Jacobian rows and row weights (constraints.hpp).
#include "marionette/kinematics/constraints.hpp"

#include <algorithm>
#include <cmath>

namespace marionette {

double orientation_length(const Skeleton& skeleton, const OrientationPin& pin) {
  return pin.length > 0.0 ? pin.length
                          : kOrientationLengthFraction * skeleton.characteristic_length();
}

double constraint_errors(const Skeleton& skeleton, const Pose& pose, const Constraints& c,
                         double* errors) {
  double worst2 = 0.0;  // the largest squared error
  for (const Pin& pin : c.pins) {
    const Vec3 e = pin.target - point_world(pose, pin.link, pin.p_body);
    *errors++ = e.x;
    *errors++ = e.y;
    *errors++ = e.z;
    worst2 = std::max(worst2, dot(e, e));
  }
  for (const OrientationPin& o : c.orientations) {
    const Mat3& r = pose.world_from_body[o.link].rotation;
    const Vec3 e = orientation_length(skeleton, o) * log_so3(o.target * glm::transpose(r));
    *errors++ = e.x;
    *errors++ = e.y;
    *errors++ = e.z;
    worst2 = std::max(worst2, dot(e, e));
  }
  if (c.com.enabled) {
    const Vec3 com = center_of_mass(skeleton, pose);
    const double ex = c.com.x - com.x, ey = c.com.y - com.y;
    *errors++ = ex;
    *errors++ = ey;
    worst2 = std::max(worst2, ex * ex + ey * ey);
  }
  return std::sqrt(worst2);
}

void constraint_jacobian(const Skeleton& skeleton, const Pose& pose, const Constraints& c,
                         ComScratch& scratch, double* jacobian) {
  const int n = skeleton.dof_count();
  for (const Pin& pin : c.pins) {
    point_jacobian(skeleton, pose, pin.link, pin.p_body, jacobian);
    jacobian += 3 * n;
  }
  for (const OrientationPin& o : c.orientations) {
    angular_jacobian(skeleton, pose, o.link, jacobian);
    const double length = orientation_length(skeleton, o);
    for (int i = 0; i < 3 * n; ++i) jacobian[i] *= length;
    jacobian += 3 * n;
  }
  if (c.com.enabled) {
    // the COM Jacobian's x and y rows; its z row goes to scratch space past them
    scratch.rows_z.resize(static_cast<std::size_t>(3 * n));
    com_jacobian(skeleton, pose, scratch, scratch.rows_z.data());
    std::copy_n(scratch.rows_z.data(), 2 * n, jacobian);
    jacobian += 2 * n;
  }
  // held DOF: no row can move them
  if (c.held.empty()) return;
  double* const first = jacobian - static_cast<std::ptrdiff_t>(c.rows()) * n;
  for (int r = 0; r < c.rows(); ++r)
    for (int k = 0; k < n; ++k)
      if (c.is_held(k)) first[static_cast<std::ptrdiff_t>(r) * n + k] = 0.0;
}

bool constraint_row_weights(const Constraints& c, double* weights) {
  bool weighted = false;
  const auto put = [&](double w, int rows) {
    for (int r = 0; r < rows; ++r) *weights++ = w;
    weighted = weighted || w != 1.0;
  };
  for (const Pin& pin : c.pins) put(pin.weight, 3);
  for (const OrientationPin& o : c.orientations) put(o.weight, 3);
  if (c.com.enabled) put(c.com.weight, 2);
  return weighted;
}

}  // namespace marionette
