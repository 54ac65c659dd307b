// IK constraints' errors, Jacobian rows and row weights (constraints.hpp).
#include "marionette/kinematics/constraints.hpp"

#include <algorithm>
#include <cmath>

namespace marionette {
namespace {

// the larger of two squared errors, a NaN counting as +infinity
inline double worse(double worst2, double e2) {
  return e2 > worst2 ? e2 : (e2 == e2 ? worst2 : INFINITY);
}

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

}  // namespace

bool Constraints::any_held() const {
  bool held = com.enabled && com.held;
  for (const Pin& pin : pins) held = held || pin.held;
  for (const OrientationPin& o : orientations) held = held || o.held;
  return held;
}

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
    worst2 = worse(worst2, dot(e, e));
  }
  for (const OrientationPin& o : c.orientations) {
    const Mat3& r = pose.world_from_body[o.link].rotation;
    const Vec3 e = orientation_length(skeleton, o) * log_so3(o.target * glm::transpose(r));
    *errors++ = e.x;
    *errors++ = e.y;
    *errors++ = e.z;
    worst2 = worse(worst2, dot(e, e));
  }
  if (c.com.enabled) {
    const Vec3 com = center_of_mass(skeleton, pose);
    const double ex = c.com.x - com.x, ey = c.com.y - com.y;
    *errors++ = ex;
    *errors++ = ey;
    worst2 = worse(worst2, ex * ex + ey * ey);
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

int constraint_row_levels(const Constraints& c, char* held) {
  int count = 0;
  const auto put = [&](bool h, int rows) {
    for (int r = 0; r < rows; ++r) *held++ = h ? 1 : 0;
    count += h ? rows : 0;
  };
  for (const Pin& pin : c.pins) put(pin.held, 3);
  for (const OrientationPin& o : c.orientations) put(o.held, 3);
  if (c.com.enabled) put(c.com.held, 2);
  return count;
}

LevelErrors level_errors(const Constraints& c, const double* errors) {
  double held2 = 0.0, pulled2 = 0.0;
  const auto take = [&](bool h, int rows) {
    double e2 = 0.0;
    for (int r = 0; r < rows; ++r) e2 += errors[r] * errors[r];
    errors += rows;
    double& worst2 = h ? held2 : pulled2;
    worst2 = worse(worst2, e2);
  };
  for (const Pin& pin : c.pins) take(pin.held, 3);
  for (const OrientationPin& o : c.orientations) take(o.held, 3);
  if (c.com.enabled) take(c.com.held, 2);
  return {std::sqrt(held2), std::sqrt(pulled2)};
}

std::string constraint_problem(const Skeleton& skeleton, const Constraints& c) {
  // checked without building strings (solvers ask every step); the message only on failure
  const auto link_ok = [&](int link) { return link >= 0 && link < skeleton.link_count(); };
  const auto weight_ok = [](double w) { return std::isfinite(w) && w > 0.0; };
  const auto fail = [](const char* kind, std::size_t i, const std::string& what) {
    return std::string(kind) + " " + std::to_string(i) + ": " + what;
  };
  for (std::size_t i = 0; i < c.pins.size(); ++i) {
    const Pin& pin = c.pins[i];
    if (!link_ok(pin.link)) return fail("pin", i, "no link " + std::to_string(pin.link));
    if (!finite(pin.target)) return fail("pin", i, "target is not finite");
    if (!finite(pin.p_body)) return fail("pin", i, "body point is not finite");
    if (!weight_ok(pin.weight)) return fail("pin", i, "weight must be finite and positive");
  }
  for (std::size_t i = 0; i < c.orientations.size(); ++i) {
    const OrientationPin& o = c.orientations[i];
    if (!link_ok(o.link)) return fail("orientation", i, "no link " + std::to_string(o.link));
    if (!finite(o.target[0]) || !finite(o.target[1]) || !finite(o.target[2]))
      return fail("orientation", i, "target is not finite");
    if (!std::isfinite(o.length) || o.length < 0.0)
      return fail("orientation", i, "length must be finite and >= 0");
    if (!weight_ok(o.weight)) return fail("orientation", i, "weight must be finite and positive");
  }
  if (c.com.enabled) {
    if (!std::isfinite(c.com.x) || !std::isfinite(c.com.y))
      return "centre of mass: target is not finite";
    if (!weight_ok(c.com.weight)) return "centre of mass: weight must be finite and positive";
  }
  return {};
}

}  // namespace marionette
