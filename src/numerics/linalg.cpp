#include "marionette/numerics/linalg.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <utility>

namespace marionette {

Matrix Matrix::identity(int n) {
  Matrix m(n, n);
  for (int i = 0; i < n; ++i) m(i, i) = 1.0;
  return m;
}

void Matrix::resize(int rows, int cols) {
  rows_ = rows;
  cols_ = cols;
  data_.resize(static_cast<std::size_t>(rows) * cols);
}

void Matrix::fill(double value) {
  std::fill(data_.begin(), data_.end(), value);
}

Matrix Matrix::operator*(const Matrix& b) const {
  assert(cols_ == b.rows_);
  Matrix c(rows_, b.cols_);
  for (int i = 0; i < rows_; ++i)
    for (int k = 0; k < cols_; ++k) {
      const double aik = (*this)(i, k);
      for (int j = 0; j < b.cols_; ++j) c(i, j) += aik * b(k, j);
    }
  return c;
}

Matrix Matrix::transposed() const {
  Matrix t(cols_, rows_);
  for (int i = 0; i < rows_; ++i)
    for (int j = 0; j < cols_; ++j) t(j, i) = (*this)(i, j);
  return t;
}

double Matrix::max_abs() const {
  double m = 0.0;
  for (double v : data_) m = std::max(m, std::abs(v));
  return m;
}

namespace {

// The row scales of the singularity test: on the stack for the fixed sizes, else a buffer kept
// per thread, so a factorisation allocates only when it meets a larger n than before.
template <int kN>
struct RowScales {
  std::array<double, kN> values;
  double* get(int) { return values.data(); }
};
template <>
struct RowScales<0> {
  double* get(int n) {
    thread_local std::vector<double> buffer;
    if (buffer.size() < static_cast<std::size_t>(n)) buffer.resize(static_cast<std::size_t>(n));
    return buffer.data();
  }
};

// The LU kernels, written once: with kN > 0 the size is a compile-time constant and the compiler
// unrolls the loops (the IK step's systems are mostly 3 x 3 to 6 x 6); kN = 0 takes n at run time.
template <int kN>
bool lu_factor_impl(double* a, int runtime_n, int* pivots) {
  const int n = kN > 0 ? kN : runtime_n;
  // each row's scale for the singularity test: its largest entry in the input (a zero row, or
  // one that is not finite, is singular)
  RowScales<kN> storage;
  double* scale = storage.get(n);
  for (int i = 0; i < n; ++i) {
    double s = 0.0;
    for (int j = 0; j < n; ++j) s = std::max(s, std::abs(a[i * n + j]));
    if (!(s > 0.0) || !std::isfinite(s)) return false;
    scale[i] = s;
  }

  for (int k = 0; k < n; ++k) {
    // partial pivoting: bring the largest |a(i,k)|, i >= k, to the diagonal
    int p = k;
    double best = std::abs(a[k * n + k]);
    for (int i = k + 1; i < n; ++i) {
      const double v = std::abs(a[i * n + k]);
      if (v > best) best = v, p = i;
    }
    pivots[k] = p;
    // singular: the pivot is lost in the rounding of its own row
    if (!(best > kSingularPivotRelative * scale[p])) return false;
    if (p != k) {
      for (int j = 0; j < n; ++j) std::swap(a[k * n + j], a[p * n + j]);
      std::swap(scale[k], scale[p]);
    }

    // eliminate below the pivot; multipliers are stored in place (the unit-lower L), and the
    // pivot's reciprocal replaces it on the diagonal so solves multiply instead of divide
    const double inv = 1.0 / a[k * n + k];
    a[k * n + k] = inv;
    for (int i = k + 1; i < n; ++i) {
      double* row_i = a + i * n;
      const double l = row_i[k] * inv;
      row_i[k] = l;
      const double* row_k = a + k * n;
      for (int j = k + 1; j < n; ++j) row_i[j] -= l * row_k[j];
    }
  }
  return true;
}

template <int kN>
void lu_solve_impl(const double* lu, int runtime_n, const int* pivots, double* b) {
  const int n = kN > 0 ? kN : runtime_n;
  // apply the row swaps, then forward-substitute L y = P b, then back-substitute U x = y
  for (int k = 0; k < n; ++k)
    if (pivots[k] != k) std::swap(b[k], b[pivots[k]]);
  for (int i = 1; i < n; ++i) {
    double s = b[i];
    for (int j = 0; j < i; ++j) s -= lu[i * n + j] * b[j];
    b[i] = s;
  }
  for (int i = n - 1; i >= 0; --i) {
    double s = b[i];
    for (int j = i + 1; j < n; ++j) s -= lu[i * n + j] * b[j];
    b[i] = s * lu[i * n + i];  // the diagonal holds 1 / u_ii
  }
}

}  // namespace

bool lu_factor(double* a, int n, int* pivots) {
  switch (n) {
    case 1:
      return lu_factor_impl<1>(a, n, pivots);
    case 2:
      return lu_factor_impl<2>(a, n, pivots);
    case 3:
      return lu_factor_impl<3>(a, n, pivots);
    case 4:
      return lu_factor_impl<4>(a, n, pivots);
    case 5:
      return lu_factor_impl<5>(a, n, pivots);
    case 6:
      return lu_factor_impl<6>(a, n, pivots);
    default:
      return lu_factor_impl<0>(a, n, pivots);
  }
}

void lu_solve(const double* lu, int n, const int* pivots, double* b) {
  switch (n) {
    case 1:
      return lu_solve_impl<1>(lu, n, pivots, b);
    case 2:
      return lu_solve_impl<2>(lu, n, pivots, b);
    case 3:
      return lu_solve_impl<3>(lu, n, pivots, b);
    case 4:
      return lu_solve_impl<4>(lu, n, pivots, b);
    case 5:
      return lu_solve_impl<5>(lu, n, pivots, b);
    case 6:
      return lu_solve_impl<6>(lu, n, pivots, b);
    default:
      return lu_solve_impl<0>(lu, n, pivots, b);
  }
}

LuFactor lu_factor(const Matrix& a) {
  assert(a.rows() == a.cols());
  LuFactor f;
  f.lu = a;
  f.pivots.assign(static_cast<std::size_t>(a.rows()), 0);
  f.ok = lu_factor(f.lu.data(), a.rows(), f.pivots.data());
  return f;
}

bool lu_solve(const LuFactor& f, const std::vector<double>& b, std::vector<double>& x) {
  if (!f.ok || static_cast<int>(b.size()) != f.lu.rows()) return false;
  x = b;
  lu_solve(f.lu.data(), f.lu.rows(), f.pivots.data(), x.data());
  return true;
}

bool solve_linear(const Matrix& a, const std::vector<double>& b, std::vector<double>& x) {
  return lu_solve(lu_factor(a), b, x);
}

}  // namespace marionette
