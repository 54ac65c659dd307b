// Small 3D math for kinematics, in double precision.
//
// CONVENTIONS (used everywhere in Marionette)
//   - Units: metres, kilograms, seconds, radians (model files may write angles as "90deg").
//   - Right-handed world frame, z up; the floor is the plane z = 0.
//   - Matrices are column-major (GLM): m[c][r] is column c, row r. A Rigid maps body -> world, so
//     p_world = world_from_body.apply(p_body). Names carry their frames: world_from_body, p_body.
//   - Rotation vectors (exponential map): r = angle * unit_axis, |r| in [0, pi] after re-centring.
//   - Quaternions (glm::dquat) are stored (w, x, y, z) as GLM does; they only appear at file
//   boundaries.
#pragma once

#include <array>
#include <cmath>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/matrix.hpp>
#include <glm/vec3.hpp>

namespace marionette {

using Vec3 = glm::dvec3;
using Mat3 = glm::dmat3;
using Mat4 = glm::dmat4;

constexpr double kPi = 3.14159265358979323846;

inline double dot(const Vec3& a, const Vec3& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double norm(const Vec3& a) {
  return std::sqrt(dot(a, a));
}
inline bool is_finite(const Vec3& a) {
  return std::isfinite(a.x) && std::isfinite(a.y) && std::isfinite(a.z);
}

// sin(x) and cos(x) together, within 2 ulp (1.1e-16 absolute) of the libm values for |x| <=
// kFastSinCosRange (falls back to libm beyond). About 3x faster than libm's sincos: forward
// kinematics calls it once per joint per step. Minimax kernels from fdlibm (Sun Microsystems,
// freely redistributable).
constexpr double kFastSinCosRange = 1e5;  // radians
inline void sin_cos(double x, double& s, double& c);

// [v]x, the matrix with skew(v) * p == cross(v, p).
Mat3 skew(const Vec3& v);

// Rotation by `angle` about the unit vector `axis` (Rodrigues' formula).
Mat3 rotation_about_axis(const Vec3& axis, double angle);

// exp([r]x): the rotation for rotation vector r.
Mat3 exp_so3(const Vec3& r);

// The rotation vector of R, with |r| in [0, pi]; inverse of exp_so3 (robust near pi).
Vec3 log_so3(const Mat3& rotation);

// Left Jacobian of SO(3): if R(t) = exp([r(t)]x) then dR/dt R^T = [J_l(r) dr/dt]x, i.e. it maps
// rotation-vector rates to angular velocity in the frame R maps into.
Mat3 so3_left_jacobian(const Vec3& r);

// The equivalent rotation vector with |r| <= pi (re-centring of the exponential map).
Vec3 recentre_rotation_vector(const Vec3& r);

// Rotation from XYZ roll-pitch-yaw as URDF defines it: R = Rz(yaw) * Ry(pitch) * Rx(roll).
Mat3 rotation_from_rpy(const Vec3& rpy);

// A rigid transform p -> rotation * p + translation (rotation orthonormal).
struct Rigid {
  Mat3 rotation{1.0};
  Vec3 translation{0.0};

  Vec3 apply(const Vec3& p) const { return rotation * p + translation; }
  Vec3 apply_vector(const Vec3& v) const { return rotation * v; }
  Rigid operator*(const Rigid& b) const {
    return {rotation * b.rotation, rotation * b.translation + translation};
  }
  Rigid inverse() const {
    const Mat3 rt = glm::transpose(rotation);
    return {rt, -(rt * translation)};
  }
  Mat4 to_mat4() const;
  // The 4x4 homogeneous matrix, column-major, 16 numbers.
  std::array<double, 16> column_major() const;
};

// ---- inline implementations ----

namespace detail {

// fdlibm's __kernel_sin / __kernel_cos coefficients on [-pi/4, pi/4] (FreeBSD msun k_sin.c,
// k_cos.c: "Copyright (C) 1993 by Sun Microsystems, Inc. Permission to use, copy, modify, and
// distribute this software is freely granted, provided that this notice is preserved.")
inline constexpr double kS1 = -1.66666666666666324348e-01, kS2 = 8.33333333332248946124e-03,
                        kS3 = -1.98412698298579493134e-04, kS4 = 2.75573137070700676789e-06,
                        kS5 = -2.50507602534068634195e-08, kS6 = 1.58969099521155010221e-10;
inline constexpr double kC1 = 4.16666666666666019037e-02, kC2 = -1.38888888888741095749e-03,
                        kC3 = 2.48015872894767294178e-05, kC4 = -2.75573143513906633035e-07,
                        kC5 = 2.08757232129817482790e-09, kC6 = -1.13596475577881948265e-11;
// pi/2 split in three parts for Cody-Waite reduction (fdlibm e_rem_pio2.c): n * kPio2Hi is exact
// for |n| < 2^20, which kFastSinCosRange keeps.
inline constexpr double kTwoOverPi = 6.36619772367581382433e-01;
inline constexpr double kPio2Hi = 1.57079632673412561417e+00, kPio2Mid = 6.07710050630396597660e-11,
                        kPio2Lo = 2.02226624871116645580e-21;
// below this |x| (a little under pi/4, so that x 2/pi rounds to 0) sin_cos needs no reduction
inline constexpr double kNoReduction = 0.785;

// sin(r) and cos(r) for |r| <= pi/4
inline void sin_cos_kernel(double r, double& sr, double& cr) {
  const double z = r * r;
  sr = r + r * z * (kS1 + z * (kS2 + z * (kS3 + z * (kS4 + z * (kS5 + z * kS6)))));
  const double hz = 0.5 * z;
  const double w = 1.0 - hz;
  cr = w +
       (((1.0 - w) - hz) + z * z * (kC1 + z * (kC2 + z * (kC3 + z * (kC4 + z * (kC5 + z * kC6))))));
}

}  // namespace detail

inline void sin_cos(double x, double& s, double& c) {
  // most joint angles: no reduction (n below would be 0 and r = x exactly)
  if (std::abs(x) <= detail::kNoReduction) {
    detail::sin_cos_kernel(x, s, c);
    return;
  }
  if (!(std::abs(x) <= kFastSinCosRange)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  // x = n pi/2 + r, |r| <= pi/4
  // round to nearest by the 1.5 * 2^52 trick (exact for |x| <= kFastSinCosRange; no libm call)
  const double n = (x * detail::kTwoOverPi + 0x1.8p52) - 0x1.8p52;
  const double r = ((x - n * detail::kPio2Hi) - n * detail::kPio2Mid) - n * detail::kPio2Lo;
  double sr, cr;
  detail::sin_cos_kernel(r, sr, cr);
  // the quadrant picks the signs and swaps
  switch (static_cast<long>(n) & 3) {
    case 0:
      s = sr, c = cr;
      break;
    case 1:
      s = cr, c = -sr;
      break;
    case 2:
      s = -sr, c = -cr;
      break;
    default:
      s = -cr, c = sr;
      break;
  }
}

}  // namespace marionette
