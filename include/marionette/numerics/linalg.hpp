// Dense linear algebra, our own: a small row-major matrix and LU factorisation with partial
// pivoting (Doolittle, P A = L U). The factor holds the unit-lower L below its diagonal, U above
// it, and 1 / u_kk on it (so solves multiply rather than divide).
//
// Contract: lu_factor returns false when a pivot is at or below kSingularPivotRelative times the
// scale of its row (the largest absolute entry of that row of the input): the matrix is then
// numerically singular, and the factor is not to be used. The test is relative to each row's own
// scale, so a matrix whose rows differ in scale but which row scaling makes well conditioned
// (diag(1e20, 1), a system of metres and radians) factors; one whose rows are dependent to within
// rounding does not. A row of zeros, or any entry that is not finite, is singular. Solves never
// divide by a pivot that failed this test.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace marionette {

// A pivot this small relative to its row's scale means "singular". 1e-14 sits two orders above
// double rounding (2.2e-16) so that exactly singular matrices, which factor to pivots of a few
// ulps of their rows, are caught, while an 8x8 Hilbert matrix (condition 1.5e10, smallest pivot
// ~1e-10 against a row scale of 1/8) is not.
constexpr double kSingularPivotRelative = 1e-14;

class Matrix {
 public:
  Matrix() = default;
  Matrix(int rows, int cols, double fill = 0.0)
      : rows_(rows), cols_(cols), data_(static_cast<std::size_t>(rows) * cols, fill) {}
  static Matrix identity(int n);

  int rows() const { return rows_; }
  int cols() const { return cols_; }
  double& operator()(int r, int c) { return data_[static_cast<std::size_t>(r) * cols_ + c]; }
  double operator()(int r, int c) const { return data_[static_cast<std::size_t>(r) * cols_ + c]; }
  double* data() { return data_.data(); }
  const double* data() const { return data_.data(); }
  double* row(int r) { return data_.data() + static_cast<std::size_t>(r) * cols_; }
  const double* row(int r) const { return data_.data() + static_cast<std::size_t>(r) * cols_; }

  // Reshape without shrinking capacity; contents are unspecified afterwards unless filled.
  void resize(int rows, int cols);
  void fill(double value);

  Matrix operator*(const Matrix& b) const;
  Matrix transposed() const;
  double max_abs() const;

 private:
  int rows_ = 0;
  int cols_ = 0;
  std::vector<double> data_;
};

// In-place LU with partial pivoting of the n x n row-major matrix `a`; pivots[k] is the row swapped
// with row k at step k. Returns false if the matrix is singular (see kSingularPivotRelative).
bool lu_factor(double* a, int n, int* pivots);

// Solves A x = b in place (b becomes x) using a factor from lu_factor that returned true.
void lu_solve(const double* lu, int n, const int* pivots, double* b);

// Solves the symmetric 3 x 3 system A x = b in place (b becomes x) by LDL^T without pivoting, for
// the IK step's damped one-pin system (positive definite); `a` holds the six distinct entries
// a00 a01 a02 a11 a12 a22. False if a pivot d_k is at or below kSingularPivotRelative times its
// diagonal entry a_kk (the scale of row k of a positive definite matrix: |a_kj| <= sqrt(a_kk
// a_jj)), or a_kk is not positive: numerically singular, indefinite, or not finite; b is then
// unchanged. As for lu_factor, diag(1e20, 1, 1) solves.
inline bool ldlt_solve_3x3(const double* a, double* b) {
  // every entry finite, or no answer (a NaN would slip through the comparisons below)
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(a[i])) return false;
  const auto singular = [](double d, double diagonal) {
    return !(diagonal > 0.0) || !(d > kSingularPivotRelative * diagonal);
  };
  // A = L D L^T, L unit lower with l10, l20, l21
  const double d0 = a[0];
  if (singular(d0, a[0])) return false;
  const double inv0 = 1.0 / d0;
  const double l10 = a[1] * inv0, l20 = a[2] * inv0;
  const double d1 = a[3] - l10 * a[1];
  if (singular(d1, a[3])) return false;
  const double inv1 = 1.0 / d1;
  const double l21 = (a[4] - l20 * a[1]) * inv1;
  const double d2 = a[5] - l20 * a[2] - l21 * l21 * d1;
  if (singular(d2, a[5])) return false;
  // L z = b, then x = L^-T D^-1 z
  const double z0 = b[0], z1 = b[1] - l10 * z0, z2 = b[2] - l20 * z0 - l21 * z1;
  const double x2 = z2 / d2;
  const double x1 = z1 * inv1 - l21 * x2;
  b[0] = z0 * inv0 - l10 * x1 - l20 * x2;
  b[1] = x1;
  b[2] = x2;
  return true;
}

// Convenience wrappers on Matrix; `x` is resized. Returns false if `a` is singular.
struct LuFactor {
  Matrix lu;
  std::vector<int> pivots;
  bool ok = false;
};
LuFactor lu_factor(const Matrix& a);
bool lu_solve(const LuFactor& f, const std::vector<double>& b, std::vector<double>& x);
bool solve_linear(const Matrix& a, const std::vector<double>& b, std::vector<double>& x);

}  // namespace marionette
