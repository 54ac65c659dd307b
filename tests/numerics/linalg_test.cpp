#include "marionette/numerics/linalg.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace marionette {
namespace {

// Solutions of well-conditioned systems must be right to this (relative to |x|).
constexpr double kSolveTolerance = 1e-12;
// An 8x8 Hilbert matrix has condition ~1.5e10, so about 16 - 10 = 6 correct digits remain.
constexpr double kHilbertTolerance = 1e-5;

std::vector<double> multiply(const Matrix& a, const std::vector<double>& x) {
  std::vector<double> b(static_cast<std::size_t>(a.rows()), 0.0);
  for (int i = 0; i < a.rows(); ++i)
    for (int j = 0; j < a.cols(); ++j) b[i] += a(i, j) * x[j];
  return b;
}

TEST(Lu, IdentityGivesRightHandSide) {
  const Matrix a = Matrix::identity(5);
  const std::vector<double> b = {1, -2, 3.5, 0, 7};
  std::vector<double> x;
  ASSERT_TRUE(solve_linear(a, b, x));
  for (int i = 0; i < 5; ++i) EXPECT_DOUBLE_EQ(x[i], b[i]);
}

TEST(Lu, KnownThreeByThree) {
  // [2 1 1; 4 -6 0; -2 7 2] x = [5 -2 9] has the solution x = (1, 1, 2):
  // 2+1+2 = 5, 4-6+0 = -2, -2+7+4 = 9.
  Matrix a(3, 3);
  const double v[9] = {2, 1, 1, 4, -6, 0, -2, 7, 2};
  for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = v[i];
  std::vector<double> x;
  ASSERT_TRUE(solve_linear(a, {5, -2, 9}, x));
  EXPECT_NEAR(x[0], 1.0, kSolveTolerance);
  EXPECT_NEAR(x[1], 1.0, kSolveTolerance);
  EXPECT_NEAR(x[2], 2.0, kSolveTolerance);
}

TEST(Lu, RandomMatricesMultiplyBack) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n : {1, 2, 3, 4, 6, 10, 25, 60}) {
    Matrix a(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) a(i, j) = u(rng);
    for (int i = 0; i < n; ++i) a(i, i) += 2.0;  // keep the condition number moderate
    std::vector<double> x_true(static_cast<std::size_t>(n));
    for (double& v : x_true) v = u(rng);
    const std::vector<double> b = multiply(a, x_true);
    std::vector<double> x;
    ASSERT_TRUE(solve_linear(a, b, x)) << "n = " << n;
    const std::vector<double> back = multiply(a, x);
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(back[i], b[i], kSolveTolerance * 10) << "n = " << n;
      EXPECT_NEAR(x[i], x_true[i], 1e-10) << "n = " << n;
    }
  }
}

TEST(Lu, SingularMatrixIsReported) {
  // row 3 = row 1 + row 2
  Matrix a(3, 3);
  const double v[9] = {1, 2, 3, 4, 5, 6, 5, 7, 9};
  for (int i = 0; i < 9; ++i) a(i / 3, i % 3) = v[i];
  EXPECT_FALSE(lu_factor(a).ok);
  std::vector<double> x;
  EXPECT_FALSE(solve_linear(a, {1, 2, 3}, x));
  EXPECT_FALSE(lu_factor(Matrix(4, 4, 0.0)).ok);  // the zero matrix
}

TEST(Lu, ZeroDiagonalNeedsPivoting) {
  // a(0,0) = 0: without row exchanges the first step would divide by zero.
  // [0 1; 1 0] x = [2 3] -> x = (3, 2)
  Matrix a(2, 2);
  a(0, 1) = 1.0;
  a(1, 0) = 1.0;
  const LuFactor f = lu_factor(a);
  ASSERT_TRUE(f.ok);
  EXPECT_EQ(f.pivots[0], 1);  // row 1 was brought up
  std::vector<double> x;
  ASSERT_TRUE(lu_solve(f, {2, 3}, x));
  EXPECT_NEAR(x[0], 3.0, kSolveTolerance);
  EXPECT_NEAR(x[1], 2.0, kSolveTolerance);
}

TEST(Lu, IllConditionedHilbert8) {
  const int n = 8;
  Matrix h(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) h(i, j) = 1.0 / (i + j + 1);
  const std::vector<double> ones(n, 1.0);
  const std::vector<double> b = multiply(h, ones);
  std::vector<double> x;
  ASSERT_TRUE(solve_linear(h, b, x)) << "Hilbert 8x8 is ill-conditioned, not singular";
  for (int i = 0; i < n; ++i) EXPECT_NEAR(x[i], 1.0, kHilbertTolerance);
}

TEST(Lu, NonFiniteInputIsSingular) {
  Matrix a = Matrix::identity(2);
  a(0, 1) = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(lu_factor(a).ok);
}

TEST(Ldlt, SymmetricThreeByThreeMatchesLu) {
  // damped normal systems J J^T + d I of random 3 x 7 Jacobians, some of them rank-deficient
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    Matrix j(3, 7);
    for (int i = 0; i < 21; ++i) j(i / 7, i % 7) = u(rng);
    if (trial % 5 == 0)
      for (int c = 0; c < 7; ++c) j(2, c) = j(0, c) - j(1, c);  // rank 2
    const double damping = trial % 3 == 0 ? 1e-9 : 1e-3;
    Matrix a = j * j.transposed();
    for (int i = 0; i < 3; ++i) a(i, i) += damping;
    const double packed[6] = {a(0, 0), a(0, 1), a(0, 2), a(1, 1), a(1, 2), a(2, 2)};
    const std::vector<double> b = {u(rng), u(rng), u(rng)};
    std::vector<double> general;
    ASSERT_TRUE(solve_linear(a, b, general)) << trial;
    std::vector<double> x = b;
    ASSERT_TRUE(ldlt_solve_3x3(packed, x.data())) << trial;
    // residuals relative to |A| |x| (x is ~1 / d where J has no rank)
    const std::vector<double> back = multiply(a, x);
    const double size = a.max_abs() * std::max({std::abs(x[0]), std::abs(x[1]), std::abs(x[2])});
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(x[i], general[i], 1e-6 * (1 + std::abs(general[i]))) << trial;
      EXPECT_NEAR(back[i], b[i], 1e-12 * (1 + size)) << trial;
    }
  }
}

TEST(Ldlt, KnownThreeByThree) {
  // A = [4 2 2; 2 5 3; 2 3 6], b = A (1, 2, 3) = (14, 21, 26)
  const double a[6] = {4, 2, 2, 5, 3, 6};
  double b[3] = {14, 21, 26};
  ASSERT_TRUE(ldlt_solve_3x3(a, b));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(b[i], i + 1.0, kSolveTolerance);
}

TEST(Ldlt, SingularIndefiniteAndNonFiniteAreReported) {
  const double singular[6] = {1, 1, 1, 1, 1, 1};  // (1 1 1)^T (1 1 1), rank 1
  const double indefinite[6] = {1, 0, 0, -1, 0, 1};
  const double zero[6] = {0, 0, 0, 0, 0, 0};
  const double nan[6] = {1, 0, 0, 1, std::nan(""), 1};
  const double inf[6] = {1, 0, 0, std::numeric_limits<double>::infinity(), 0, 1};
  for (const double* a : {singular, indefinite, zero, nan, inf}) {
    double b[3] = {1, 2, 3};
    EXPECT_FALSE(ldlt_solve_3x3(a, b));
    EXPECT_EQ(b[0], 1.0);  // unchanged
  }
}

// ---- badly scaled rows: the singularity test is relative to each row's own scale

// A random n x n system with row i scaled by 10^e_i, e_i in [-20, 20]: well conditioned once its
// rows are scaled back (the LU's contract), so it must solve.
Matrix row_scaled_random(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> e(-20, 20);
  Matrix a(n, n);
  for (int i = 0; i < n; ++i) {
    const double scale = std::pow(10.0, e(rng));
    for (int j = 0; j < n; ++j) a(i, j) = u(rng) * scale;
    a(i, i) += 3.0 * scale;  // diagonally dominant within the row: well conditioned
  }
  return a;
}

TEST(Lu, PerfectlyConditionedButBadlyScaledDiagonalSolves) {
  // diag(1e20, 1): condition 1e20 as a matrix, 1 once each row is divided by its scale
  Matrix a(2, 2);
  a(0, 0) = 1e20;
  a(1, 1) = 1.0;
  std::vector<double> x;
  ASSERT_TRUE(solve_linear(a, {3e20, 4.0}, x));
  EXPECT_DOUBLE_EQ(x[0], 3.0);
  EXPECT_DOUBLE_EQ(x[1], 4.0);
  // the fixed-size 3 x 3 path and the symmetric LDL^T say the same of diag(1e20, 1, 1)
  double a3[9] = {1e20, 0, 0, 0, 1, 0, 0, 0, 1}, b3[3] = {2e20, 5, 6};
  int pivots[3];
  ASSERT_TRUE(lu_factor(a3, 3, pivots));
  lu_solve(a3, 3, pivots, b3);
  EXPECT_DOUBLE_EQ(b3[0], 2.0);
  EXPECT_DOUBLE_EQ(b3[2], 6.0);
  const double packed[6] = {1e20, 0, 0, 1, 0, 1};
  double y[3] = {1e20, 7, 8};
  ASSERT_TRUE(ldlt_solve_3x3(packed, y));
  EXPECT_DOUBLE_EQ(y[0], 1.0);
  EXPECT_DOUBLE_EQ(y[1], 7.0);
  // and the other way round: a tiny row
  Matrix tiny = Matrix::identity(4);
  tiny(3, 3) = 1e-30;
  ASSERT_TRUE(solve_linear(tiny, {1, 1, 1, 1e-30}, x));
  EXPECT_DOUBLE_EQ(x[3], 1.0);
}

TEST(Lu, BadlyScaledRowsSolveAsEigenDoes) {
  // against Eigen's partial-pivoting LU, an independent implementation, on every size path
  // (the written-out 1..6 and the run-time one)
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n : {1, 2, 3, 4, 5, 6, 7, 12}) {
    for (int trial = 0; trial < 50; ++trial) {
      const Matrix a = row_scaled_random(n, rng);
      std::vector<double> x_true(static_cast<std::size_t>(n));
      for (double& v : x_true) v = u(rng);
      const std::vector<double> b = multiply(a, x_true);
      Eigen::MatrixXd ea(n, n);
      Eigen::VectorXd eb(n);
      for (int i = 0; i < n; ++i) {
        eb(i) = b[i];
        for (int j = 0; j < n; ++j) ea(i, j) = a(i, j);
      }
      const Eigen::VectorXd expected = ea.partialPivLu().solve(eb);
      std::vector<double> x;
      ASSERT_TRUE(solve_linear(a, b, x)) << "n " << n << " trial " << trial;
      for (int i = 0; i < n; ++i) {
        EXPECT_NEAR(x[i], expected(i), 1e-12) << "n " << n << " trial " << trial;
        EXPECT_NEAR(x[i], x_true[i], 1e-10) << "n " << n << " trial " << trial;
      }
    }
  }
}

TEST(Lu, DependentRowsOfDifferentScalesAreSingular) {
  // row 2 = 1e20 (row 0 + row 1), row 3 = 1e-20 row 0: rank 2 whatever the scales
  Matrix a(4, 4);
  const double r0[4] = {1, 2, 3, 4}, r1[4] = {-2, 1, 0.5, 3};
  for (int j = 0; j < 4; ++j) {
    a(0, j) = r0[j];
    a(1, j) = r1[j];
    a(2, j) = 1e20 * (r0[j] + r1[j]);
    a(3, j) = 1e-20 * r0[j];
  }
  EXPECT_FALSE(lu_factor(a).ok);
  double a3[9] = {1, 2, 3, 1e20, 2e20, 3e20, 0, 1, 1};
  int pivots[3];
  EXPECT_FALSE(lu_factor(a3, 3, pivots));
  // a rank-one symmetric matrix scaled unevenly
  const double s = 1e10;
  const double packed[6] = {s * s, s, s, 1, 1, 1};  // (s, 1, 1)^T (s, 1, 1)
  double y[3] = {1, 2, 3};
  EXPECT_FALSE(ldlt_solve_3x3(packed, y));
  // a zero row is singular at any scale
  Matrix z = Matrix::identity(3);
  z(1, 1) = 0.0;
  EXPECT_FALSE(lu_factor(z).ok);
}

TEST(Matrix, MultiplyAndTranspose) {
  Matrix a(2, 3);
  for (int i = 0; i < 6; ++i) a(i / 3, i % 3) = i + 1;  // [1 2 3; 4 5 6]
  const Matrix ata = a.transposed() * a;                // 3x3
  ASSERT_EQ(ata.rows(), 3);
  EXPECT_DOUBLE_EQ(ata(0, 0), 1 + 16);
  EXPECT_DOUBLE_EQ(ata(1, 2), 2 * 3 + 5 * 6);
  EXPECT_DOUBLE_EQ(a.max_abs(), 6.0);
}

}  // namespace
}  // namespace marionette
