// Euler angles for BVH files (bvh.hpp): a rotation from three angles about axes taken in the
// order listed, and back.
#include <array>
#include <cmath>

#include "marionette/formats/bvh.hpp"

namespace marionette {

Mat3 rotation_from_euler(const std::array<int, 3>& axes, const Vec3& angles) {
  Mat3 r(1.0);
  for (int i = 0; i < 3; ++i) {
    Vec3 e(0.0);
    e[axes[static_cast<std::size_t>(i)]] = 1.0;
    r = r * rotation_about_axis(e, angles[i]);
  }
  return r;
}

Vec3 euler_from_rotation(const Mat3& rotation, const std::array<int, 3>& axes) {
  // Relabel the axes so the order reads as x, y, z: with P = [e_a0 e_a1 e_a2], P^T R P is
  // Rx(a) Ry(b) Rz(c) for an even permutation and Rx(-a) Ry(-b) Rz(-c) for an odd one (conjugating
  // by a reflection reverses angles). For Rx(a) Ry(b) Rz(c), row-major m(r, c):
  //   m(0,2) = sin b,  m(1,2) = -sin a cos b,  m(2,2) = cos a cos b,
  //   m(0,1) = -cos b sin c,  m(0,0) = cos b cos c
  constexpr double kGimbalCos = 1e-9;  // cos b below this: a and c are not separable
  const auto m = [&](int r, int c) {
    return rotation[axes[static_cast<std::size_t>(c)]][axes[static_cast<std::size_t>(r)]];
  };
  const bool even = (axes[1] - axes[0] + 3) % 3 == 1;
  const double sb = m(0, 2);
  const double cb = std::hypot(m(0, 0), m(0, 1));
  double a, b = std::atan2(sb, cb), c;
  if (cb > kGimbalCos) {
    a = std::atan2(-m(1, 2), m(2, 2));
    c = std::atan2(-m(0, 1), m(0, 0));
  } else {
    // b = +-pi/2: m(1,0) = sin(a +- c), m(1,1) = cos(a +- c); put it all in a
    c = 0.0;
    a = std::atan2(sb > 0.0 ? m(1, 0) : -m(1, 0), m(1, 1));
  }
  if (!even) a = -a, b = -b, c = -c;
  return {a, b, c};
}

}  // namespace marionette
