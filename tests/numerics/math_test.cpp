#include "marionette/numerics/math.hpp"

#include <gtest/gtest.h>

#include <random>

namespace marionette {
namespace {

constexpr double kTolerance = 1e-12;

void expect_mat_near(const Mat3& a, const Mat3& b, double tol) {
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r)
      EXPECT_NEAR(a[c][r], b[c][r], tol) << "at column " << c << " row " << r;
}

TEST(Math, RotationAboutZTurnsXToY) {
  const Vec3 v = rotation_about_axis({0, 0, 1}, kPi / 2) * Vec3(1, 0, 0);
  EXPECT_NEAR(v.x, 0.0, kTolerance);
  EXPECT_NEAR(v.y, 1.0, kTolerance);
  EXPECT_NEAR(v.z, 0.0, kTolerance);
}

TEST(Math, SkewIsCrossProduct) {
  const Vec3 a(0.3, -1.2, 2.0), b(-0.7, 0.4, 1.1);
  const Vec3 c1 = skew(a) * b, c2 = cross(a, b);
  EXPECT_NEAR(c1.x, c2.x, kTolerance);
  EXPECT_NEAR(c1.y, c2.y, kTolerance);
  EXPECT_NEAR(c1.z, c2.z, kTolerance);
}

TEST(Math, ExpLogRoundTrip) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 200; ++i) {
    Vec3 r(u(rng), u(rng), u(rng));
    r *= (i % 4 == 0 ? 1e-6 : 3.1) / norm(r) * std::abs(u(rng));
    const Vec3 back = log_so3(exp_so3(r));
    EXPECT_NEAR(back.x, r.x, 1e-9);
    EXPECT_NEAR(back.y, r.y, 1e-9);
    EXPECT_NEAR(back.z, r.z, 1e-9);
  }
  // near pi the axis sign is ambiguous, but the rotation must be the same
  const Vec3 r(0, kPi - 1e-9, 0);
  expect_mat_near(exp_so3(log_so3(exp_so3(r))), exp_so3(r), 1e-9);
}

TEST(Math, LeftJacobianMatchesFiniteDifferences) {
  // d/dt exp(r + t e_k) exp(r)^T at t = 0 is [J_l(r) e_k]x
  const Vec3 r(0.4, -0.9, 1.3);
  const Mat3 jl = so3_left_jacobian(r);
  const Mat3 rt = glm::transpose(exp_so3(r));
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    Vec3 d(0.0);
    d[k] = h;
    const Mat3 dr = (exp_so3(r + d) - exp_so3(r - d)) * (1.0 / (2 * h));
    const Mat3 w = dr * rt;  // skew of the angular velocity
    const Vec3 omega(w[1][2], w[2][0], w[0][1]);
    EXPECT_NEAR(omega.x, jl[k].x, 1e-8);
    EXPECT_NEAR(omega.y, jl[k].y, 1e-8);
    EXPECT_NEAR(omega.z, jl[k].z, 1e-8);
  }
}

TEST(Math, RecentreKeepsTheRotation) {
  const Vec3 r(0, 0, 1.5 * kPi);
  const Vec3 c = recentre_rotation_vector(r);
  EXPECT_LE(norm(c), kPi + kTolerance);
  expect_mat_near(exp_so3(c), exp_so3(r), 1e-12);
}

TEST(Math, RigidComposeAndInverse) {
  const Rigid a{rotation_about_axis(glm::normalize(Vec3(1, 2, 3)), 0.7), {1, -2, 0.5}};
  const Rigid id = a * a.inverse();
  expect_mat_near(id.rotation, Mat3(1.0), kTolerance);
  EXPECT_NEAR(norm(id.translation), 0.0, kTolerance);
  const auto m = a.column_major();
  EXPECT_DOUBLE_EQ(m[12], 1.0);  // translation is the last column
  EXPECT_DOUBLE_EQ(m[15], 1.0);
}

TEST(Math, RpyIsZYX) {
  // yaw 90 deg alone turns x to y; roll 90 deg alone turns y to z
  const Vec3 a = rotation_from_rpy({0, 0, kPi / 2}) * Vec3(1, 0, 0);
  EXPECT_NEAR(a.y, 1.0, kTolerance);
  const Vec3 b = rotation_from_rpy({kPi / 2, 0, 0}) * Vec3(0, 1, 0);
  EXPECT_NEAR(b.z, 1.0, kTolerance);
}

TEST(Math, FastSinCosMatchesLibm) {
  // within 2 ulp of libm's (correctly rounded in practice) values across the fast range, and
  // exactly libm's beyond it
  std::mt19937 rng(5);
  const auto ulp_error = [](double got, double want) {
    const double ulp = std::nextafter(std::abs(want), INFINITY) - std::abs(want);
    return std::abs(got - want) / std::max(ulp, 1e-300);
  };
  double worst = 0.0;
  for (double range : {1e-6, 0.1, 1.0, kPi, 10.0, 1e3, 1e5}) {
    std::uniform_real_distribution<double> u(-range, range);
    for (int i = 0; i < 20000; ++i) {
      const double x = u(rng);
      double s, c;
      sin_cos(x, s, c);
      // near a zero of sin or cos, the absolute error is what matters
      worst =
          std::max(worst, std::min(ulp_error(s, std::sin(x)), std::abs(s - std::sin(x)) / 2.2e-16));
      worst =
          std::max(worst, std::min(ulp_error(c, std::cos(x)), std::abs(c - std::cos(x)) / 2.2e-16));
    }
  }
  EXPECT_LE(worst, 2.0);
  double s, c;
  sin_cos(3e7, s, c);
  EXPECT_EQ(s, std::sin(3e7));
  EXPECT_EQ(c, std::cos(3e7));
  sin_cos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  sin_cos(NAN, s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

}  // namespace
}  // namespace marionette
