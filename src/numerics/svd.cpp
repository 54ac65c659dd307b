// One-sided Jacobi SVD; the method and the contract are in svd.hpp.
#include "marionette/numerics/svd.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace marionette {

bool svd(const double* a, int rows, int cols, Svd& out) {
  const bool tall = rows >= cols;
  const int k = std::min(rows, cols);
  const int len = tall ? rows : cols;  // length of a column of B
  const std::size_t uk = static_cast<std::size_t>(k);
  const std::size_t ulen = static_cast<std::size_t>(len);
  out.rows = rows, out.cols = cols, out.k = k, out.sweeps = 0;
  out.u.assign(static_cast<std::size_t>(rows) * uk, 0.0);
  out.v.assign(static_cast<std::size_t>(cols) * uk, 0.0);
  out.s.assign(uk, 0.0);
  out.b.resize(ulen * uk);
  out.g.assign(uk * uk, 0.0);
  out.order.resize(uk);
  if (k == 0) return true;

  // B column-major (column j at b + j * len): the columns of A, or the rows of A when wide
  double* b = out.b.data();
  double* g = out.g.data();  // G column-major, starts as the identity
  for (int i = 0; i < rows; ++i)
    for (int j = 0; j < cols; ++j) {
      const double x = a[static_cast<std::size_t>(i) * cols + j];
      if (!std::isfinite(x)) {
        out.b.assign(out.b.size(), 0.0);
        return false;
      }
      if (tall)
        b[static_cast<std::size_t>(j) * ulen + i] = x;
      else
        b[static_cast<std::size_t>(i) * ulen + j] = x;
    }
  for (int j = 0; j < k; ++j) g[static_cast<std::size_t>(j) * uk + j] = 1.0;

  // sweeps of rotations over every pair of columns until none is needed; the squared column
  // norms are carried along (|c b_p - s b_q|^2 = c^2 alpha - 2 c s gamma + s^2 beta) and
  // recomputed at the start of each sweep so that rounding does not accumulate
  double* norm2 = out.s.data();  // scratch until the end
  bool converged = false;
  while (!converged && out.sweeps < kSvdMaxSweeps) {
    ++out.sweeps;
    converged = true;
    for (int j = 0; j < k; ++j) {
      const double* bj = b + static_cast<std::size_t>(j) * ulen;
      double n2 = 0.0;
      for (int i = 0; i < len; ++i) n2 += bj[i] * bj[i];
      norm2[j] = n2;
    }
    for (int p = 0; p < k - 1; ++p)
      for (int q = p + 1; q < k; ++q) {
        double* bp = b + static_cast<std::size_t>(p) * ulen;
        double* bq = b + static_cast<std::size_t>(q) * ulen;
        const double alpha = norm2[p], beta = norm2[q];
        double gamma = 0.0;
        for (int i = 0; i < len; ++i) gamma += bp[i] * bq[i];
        if (!(std::abs(gamma) > kSvdOrthogonality * std::sqrt(alpha) * std::sqrt(beta))) continue;
        converged = false;
        // the rotation that makes columns p and q orthogonal (the smaller of the two angles)
        const double zeta = (beta - alpha) / (2.0 * gamma);
        const double t = (zeta >= 0.0 ? 1.0 : -1.0) / (std::abs(zeta) + std::hypot(1.0, zeta));
        const double c = 1.0 / std::sqrt(1.0 + t * t);
        const double s = c * t;
        for (int i = 0; i < len; ++i) {
          const double x = bp[i], y = bq[i];
          bp[i] = c * x - s * y;
          bq[i] = s * x + c * y;
        }
        norm2[p] = std::max(0.0, c * c * alpha - 2.0 * c * s * gamma + s * s * beta);
        norm2[q] = std::max(0.0, s * s * alpha + 2.0 * c * s * gamma + c * c * beta);
        double* gp = g + static_cast<std::size_t>(p) * uk;
        double* gq = g + static_cast<std::size_t>(q) * uk;
        for (int i = 0; i < k; ++i) {
          const double x = gp[i], y = gq[i];
          gp[i] = c * x - s * y;
          gq[i] = s * x + c * y;
        }
      }
  }

  // singular values are the column norms of W = B G; sort them descending
  for (int j = 0; j < k; ++j) {
    const double* bj = b + static_cast<std::size_t>(j) * ulen;
    double n2 = 0.0;
    for (int i = 0; i < len; ++i) n2 += bj[i] * bj[i];
    out.s[j] = std::sqrt(n2);
    out.order[j] = j;
  }
  std::sort(out.order.begin(), out.order.end(),
            [&](int x, int y) { return out.s[x] > out.s[y] || (out.s[x] == out.s[y] && x < y); });

  // W / s is one side, G the other
  double* w_side = tall ? out.u.data() : out.v.data();
  double* g_side = tall ? out.v.data() : out.u.data();
  for (int j = 0; j < k; ++j) {
    const int src = out.order[j];
    const double sigma = out.s[src];
    const double* wj = b + static_cast<std::size_t>(src) * ulen;
    const double inv = sigma > 0.0 ? 1.0 / sigma : 0.0;
    for (int i = 0; i < len; ++i) w_side[static_cast<std::size_t>(i) * uk + j] = wj[i] * inv;
    const double* gj = g + static_cast<std::size_t>(src) * uk;
    for (int i = 0; i < k; ++i) g_side[static_cast<std::size_t>(i) * uk + j] = gj[i];
  }
  // s itself in the same (descending) order
  std::sort(out.s.begin(), out.s.end(), [](double x, double y) { return x > y; });
  return converged;
}

}  // namespace marionette
