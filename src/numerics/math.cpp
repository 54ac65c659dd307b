#include "marionette/numerics/math.hpp"

#include <algorithm>

namespace marionette {
namespace {

// Below this angle (radians) the exp-map coefficients use their Taylor series: the closed forms
// lose all precision as 1 - cos(theta) underflows relative to theta^2.
constexpr double kSmallAngle = 1e-4;

}  // namespace

Mat3 skew(const Vec3& v) {
  // column-major: columns are skew(v) * e_x, e_y, e_z
  return Mat3(0.0, v.z, -v.y,   // column 0
              -v.z, 0.0, v.x,   // column 1
              v.y, -v.x, 0.0);  // column 2
}

Mat3 rotation_about_axis(const Vec3& axis, double angle) {
  // R = c I + s [u]x + (1 - c) u u^T
  double s, c;
  sin_cos(angle, s, c);
  const double t = 1.0 - c;
  const double x = axis.x, y = axis.y, z = axis.z;
  return Mat3(c + t * x * x, t * x * y + s * z, t * x * z - s * y,   // column 0
              t * x * y - s * z, c + t * y * y, t * y * z + s * x,   // column 1
              t * x * z + s * y, t * y * z - s * x, c + t * z * z);  // column 2
}

Mat3 exp_so3(const Vec3& r) {
  const double theta = norm(r);
  if (theta < kSmallAngle) {
    // R = I + K + K^2 / 2 + O(theta^3)
    const Mat3 k = skew(r);
    return Mat3(1.0) + k + 0.5 * (k * k);
  }
  return rotation_about_axis(r / theta, theta);
}

Vec3 log_so3(const Mat3& m) {
  // via the unit quaternion (Shepperd's method picks the best-conditioned component)
  const double trace = m[0][0] + m[1][1] + m[2][2];
  double w, x, y, z;
  if (trace > m[0][0] && trace > m[1][1] && trace > m[2][2]) {
    const double s = 2.0 * std::sqrt(1.0 + trace);
    w = 0.25 * s;
    x = (m[1][2] - m[2][1]) / s;
    y = (m[2][0] - m[0][2]) / s;
    z = (m[0][1] - m[1][0]) / s;
  } else if (m[0][0] > m[1][1] && m[0][0] > m[2][2]) {
    const double s = 2.0 * std::sqrt(std::max(0.0, 1.0 + m[0][0] - m[1][1] - m[2][2]));
    w = (m[1][2] - m[2][1]) / s;
    x = 0.25 * s;
    y = (m[1][0] + m[0][1]) / s;
    z = (m[2][0] + m[0][2]) / s;
  } else if (m[1][1] > m[2][2]) {
    const double s = 2.0 * std::sqrt(std::max(0.0, 1.0 + m[1][1] - m[0][0] - m[2][2]));
    w = (m[2][0] - m[0][2]) / s;
    x = (m[1][0] + m[0][1]) / s;
    y = 0.25 * s;
    z = (m[2][1] + m[1][2]) / s;
  } else {
    const double s = 2.0 * std::sqrt(std::max(0.0, 1.0 + m[2][2] - m[0][0] - m[1][1]));
    w = (m[0][1] - m[1][0]) / s;
    x = (m[2][0] + m[0][2]) / s;
    y = (m[2][1] + m[1][2]) / s;
    z = 0.25 * s;
  }
  if (w < 0.0) w = -w, x = -x, y = -y, z = -z;  // the short way round: angle in [0, pi]
  const double v = std::sqrt(x * x + y * y + z * z);
  if (v < 1e-300) return Vec3(0.0);
  const double angle = 2.0 * std::atan2(v, w);
  return Vec3(x, y, z) * (angle / v);
}

Mat3 so3_left_jacobian(const Vec3& r) {
  // J_l = I + (1 - cos t) / t^2 K + (t - sin t) / t^3 K^2
  const double theta2 = dot(r, r);
  const double theta = std::sqrt(theta2);
  double a, b;
  if (theta < kSmallAngle) {
    a = 0.5 - theta2 / 24.0;
    b = 1.0 / 6.0 - theta2 / 120.0;
  } else {
    a = (1.0 - std::cos(theta)) / theta2;
    b = (theta - std::sin(theta)) / (theta2 * theta);
  }
  const Mat3 k = skew(r);
  return Mat3(1.0) + a * k + b * (k * k);
}

Vec3 recentre_rotation_vector(const Vec3& r) {
  const double theta = norm(r);
  if (theta <= kPi) return r;
  // the same rotation is angle - 2 pi k about the same axis; pick the one in [-pi, pi]
  const double wrapped = std::remainder(theta, 2.0 * kPi);
  return r * (wrapped / theta);
}

Mat3 rotation_from_rpy(const Vec3& rpy) {
  return rotation_about_axis({0, 0, 1}, rpy.z) * rotation_about_axis({0, 1, 0}, rpy.y) *
         rotation_about_axis({1, 0, 0}, rpy.x);
}

Mat4 Rigid::to_mat4() const {
  Mat4 m(1.0);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) m[c][r] = rotation[c][r];
  m[3][0] = translation.x;
  m[3][1] = translation.y;
  m[3][2] = translation.z;
  return m;
}

std::array<double, 16> Rigid::column_major() const {
  const Mat4 m = to_mat4();
  std::array<double, 16> out{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[c * 4 + r] = m[c][r];
  return out;
}

}  // namespace marionette
