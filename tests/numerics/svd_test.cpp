#include "marionette/numerics/svd.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace marionette {
namespace {

// Reconstruction and orthonormality hold to this, relative to the largest singular value.
constexpr double kTolerance = 1e-12;

std::vector<double> random_matrix(int rows, int cols, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> a(static_cast<std::size_t>(rows) * cols);
  for (double& x : a) x = u(rng);
  return a;
}

// max |A - U diag(s) V^T|
double reconstruction_error(const std::vector<double>& a, const Svd& d) {
  double worst = 0.0;
  for (int i = 0; i < d.rows; ++i)
    for (int j = 0; j < d.cols; ++j) {
      double s = 0.0;
      for (int l = 0; l < d.k; ++l) s += d.u[i * d.k + l] * d.s[l] * d.v[j * d.k + l];
      worst = std::max(worst, std::abs(a[i * d.cols + j] - s));
    }
  return worst;
}

// max |X^T X - I| over the columns of the n x k row-major X whose singular value is non-zero
double orthonormality_error(const std::vector<double>& x, int n, const Svd& d) {
  double worst = 0.0;
  for (int p = 0; p < d.k; ++p)
    for (int q = 0; q < d.k; ++q) {
      if (d.s[p] == 0.0 || d.s[q] == 0.0) continue;
      double s = 0.0;
      for (int i = 0; i < n; ++i) s += x[i * d.k + p] * x[i * d.k + q];
      worst = std::max(worst, std::abs(s - (p == q ? 1.0 : 0.0)));
    }
  return worst;
}

void expect_valid(const std::vector<double>& a, const Svd& d, const char* what) {
  const double scale = std::max(1.0, d.s.empty() ? 0.0 : d.s[0]);
  EXPECT_LE(reconstruction_error(a, d), kTolerance * scale) << what;
  EXPECT_LE(orthonormality_error(d.u, d.rows, d), kTolerance) << what;
  EXPECT_LE(orthonormality_error(d.v, d.cols, d), kTolerance) << what;
  for (int l = 0; l < d.k; ++l) {
    EXPECT_GE(d.s[l], 0.0) << what;
    if (l > 0) {
      EXPECT_LE(d.s[l], d.s[l - 1]) << what;
    }
  }
}

TEST(Svd, IdentityHasUnitSingularValues) {
  const std::vector<double> a = {1, 0, 0, 0, 1, 0, 0, 0, 1};
  Svd d;
  ASSERT_TRUE(svd(a.data(), 3, 3, d));
  for (double s : d.s) EXPECT_DOUBLE_EQ(s, 1.0);
  expect_valid(a, d, "identity");
}

TEST(Svd, KnownTwoByTwo) {
  // [[3, 0], [4, 5]]: s1^2 + s2^2 = |A|_F^2 = 50 and s1 s2 = |det| = 15, so s^2 = 25 +- 20:
  // s = sqrt(45) = 3 sqrt(5) and sqrt(5)
  const std::vector<double> a = {3, 0, 4, 5};
  Svd d;
  ASSERT_TRUE(svd(a.data(), 2, 2, d));
  EXPECT_NEAR(d.s[0], 3.0 * std::sqrt(5.0), 1e-14);
  EXPECT_NEAR(d.s[1], std::sqrt(5.0), 1e-14);
  expect_valid(a, d, "2x2");
}

TEST(Svd, RandomMatricesReconstructWideAndTall) {
  std::mt19937 rng(1);
  const int shapes[][2] = {{3, 10}, {10, 3}, {6, 6}, {12, 40}, {40, 12}, {1, 5}, {5, 1}, {2, 30}};
  for (const auto& shape : shapes)
    for (int trial = 0; trial < 5; ++trial) {
      const std::vector<double> a = random_matrix(shape[0], shape[1], rng);
      Svd d;
      EXPECT_TRUE(svd(a.data(), shape[0], shape[1], d));
      EXPECT_EQ(d.k, std::min(shape[0], shape[1]));
      expect_valid(a, d, (std::to_string(shape[0]) + "x" + std::to_string(shape[1])).c_str());
    }
}

// The matrix as Eigen holds it.
Eigen::MatrixXd to_eigen(const std::vector<double>& a, int rows, int cols) {
  Eigen::MatrixXd m(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) m(i, j) = a[static_cast<std::size_t>(i) * cols + j];
  return m;
}

TEST(Svd, AgreesWithEigensJacobiSvd) {
  // Eigen's two-sided Jacobi SVD, an independent implementation: the same singular values, and
  // the same singular subspaces (columns equal up to sign where the singular values are distinct:
  // |u_ours . u_eigen| = 1), on tall, wide, square, rank-deficient and badly scaled matrices
  std::mt19937 rng(31);
  const int shapes[][2] = {{3, 7}, {7, 3}, {6, 6}, {9, 24}, {24, 9}, {1, 4}, {4, 1}};
  for (const auto& shape : shapes)
    for (int trial = 0; trial < 6; ++trial) {
      const int m = shape[0], n = shape[1];
      std::vector<double> a = random_matrix(m, n, rng);
      if (trial % 3 == 1 && m > 1)  // rank deficient: the last row a sum of the first two
        for (int j = 0; j < n; ++j) a[(m - 1) * n + j] = a[j] + (m > 2 ? a[n + j] : 0.0);
      if (trial % 3 == 2)  // columns of scales 1e-6 .. 1e6
        for (int i = 0; i < m; ++i)
          for (int j = 0; j < n; ++j)
            a[i * n + j] *= std::pow(10.0, 6.0 - 12.0 * j / std::max(1, n - 1));
      Svd d;
      ASSERT_TRUE(svd(a.data(), m, n, d));
      const Eigen::JacobiSVD<Eigen::MatrixXd> e(to_eigen(a, m, n),
                                                Eigen::ComputeThinU | Eigen::ComputeThinV);
      const Eigen::VectorXd& es = e.singularValues();
      ASSERT_EQ(es.size(), d.k);
      const std::string what =
          std::to_string(m) + "x" + std::to_string(n) + " trial " + std::to_string(trial);
      for (int l = 0; l < d.k; ++l) EXPECT_NEAR(d.s[l], es(l), 1e-12 * es(0)) << what << " s" << l;
      for (int l = 0; l < d.k; ++l) {
        // distinct and well above rounding: the singular vectors are determined up to sign
        const double gap =
            std::min(l > 0 ? es(l - 1) - es(l) : es(0), l + 1 < d.k ? es(l) - es(l + 1) : es(l));
        if (gap < 1e-6 * es(0) || es(l) < 1e-6 * es(0)) continue;
        double uu = 0.0, vv = 0.0;
        for (int i = 0; i < m; ++i) uu += d.u[i * d.k + l] * e.matrixU()(i, l);
        for (int j = 0; j < n; ++j) vv += d.v[j * d.k + l] * e.matrixV()(j, l);
        EXPECT_NEAR(std::abs(uu), 1.0, 1e-9) << what << " u" << l;
        EXPECT_NEAR(std::abs(vv), 1.0, 1e-9) << what << " v" << l;
        EXPECT_GT(uu * vv, 0.0) << what << ": u and v flipped apart " << l;
      }
    }
}

TEST(Svd, RankDeficientHasZeroTrailingSingularValues) {
  // A = B C with B m x r and C r x n random: rank r, so s_r.. vanish (to rounding)
  std::mt19937 rng(2);
  const int cases[][3] = {{6, 9, 2}, {9, 6, 3}, {3, 10, 2}, {12, 12, 1}};
  for (const auto& c : cases) {
    const int m = c[0], n = c[1], r = c[2];
    const std::vector<double> b = random_matrix(m, r, rng), cm = random_matrix(r, n, rng);
    std::vector<double> a(static_cast<std::size_t>(m) * n, 0.0);
    for (int i = 0; i < m; ++i)
      for (int j = 0; j < n; ++j)
        for (int l = 0; l < r; ++l) a[i * n + j] += b[i * r + l] * cm[l * n + j];
    Svd d;
    EXPECT_TRUE(svd(a.data(), m, n, d));
    EXPECT_GT(d.s[r - 1], 1e-3 * d.s[0]);
    for (int l = r; l < d.k; ++l) EXPECT_LE(d.s[l], 1e-14 * d.s[0]) << m << "x" << n << " l " << l;
    expect_valid(a, d, "rank deficient");
  }
}

TEST(Svd, ExactlySingularAndZero) {
  // a zero column: s = (1, 0) and the zero singular value's U column is zero (contract)
  const std::vector<double> a = {1, 0, 0, 0, 2, 0};  // 3 x 2, columns (1, 0, 2) and 0
  Svd d;
  ASSERT_TRUE(svd(a.data(), 3, 2, d));
  EXPECT_NEAR(d.s[0], std::sqrt(5.0), 1e-15);
  EXPECT_EQ(d.s[1], 0.0);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(d.u[i * 2 + 1], 0.0);
  expect_valid(a, d, "zero column");
  // the zero matrix: every singular value zero, and the decomposition reconstructs it
  const std::vector<double> z(12, 0.0);
  ASSERT_TRUE(svd(z.data(), 3, 4, d));
  for (double s : d.s) EXPECT_EQ(s, 0.0);
  expect_valid(z, d, "zero");
}

TEST(Svd, IllConditionedHilbertKeepsSmallSingularValuesAccurate) {
  // The 8 x 8 Hilbert matrix H (condition 1.5e10) and its exact integer inverse, from
  // (H^-1)_ij = (-1)^(i+j) (i+j-1) C(n+i-1, n-j) C(n+j-1, n-i) C(i+j-2, i-1)^2 (1-based): the
  // smallest singular value of H is 1 / the largest of H^-1, and the largest of H 1 / the smallest
  // of H^-1. Rounding H's entries alone can move its smallest singular value by condition * eps
  // = 3e-6 relative; Jacobi stays within 1e-6 (it measures 1e-7 and 3e-9).
  const int n = 8;
  auto binom = [](int top, int k) {
    double r = 1.0;
    for (int i = 1; i <= k; ++i) r = r * (top - k + i) / i;
    return std::round(r);
  };
  std::vector<double> h(n * n), inv(n * n);
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j) {
      h[(i - 1) * n + j - 1] = 1.0 / (i + j - 1);
      const double c = binom(i + j - 2, i - 1);
      inv[(i - 1) * n + j - 1] = ((i + j) % 2 ? -1.0 : 1.0) * (i + j - 1) *
                                 binom(n + i - 1, n - j) * binom(n + j - 1, n - i) * c * c;
    }
  Svd dh, di;
  ASSERT_TRUE(svd(h.data(), n, n, dh));
  ASSERT_TRUE(svd(inv.data(), n, n, di));
  EXPECT_NEAR(dh.s[n - 1] * di.s[0], 1.0, 1e-6);
  EXPECT_NEAR(dh.s[0] * di.s[n - 1], 1.0, 1e-6);
  EXPECT_GT(dh.s[0] / dh.s[n - 1], 1e10);
  expect_valid(h, dh, "hilbert");
}

TEST(Svd, NonFiniteInputIsRefused) {
  std::vector<double> a = {1, 2, 3, std::numeric_limits<double>::quiet_NaN()};
  Svd d;
  EXPECT_FALSE(svd(a.data(), 2, 2, d));
  for (double s : d.s) EXPECT_EQ(s, 0.0);
  a[3] = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(svd(a.data(), 2, 2, d));
}

}  // namespace
}  // namespace marionette
