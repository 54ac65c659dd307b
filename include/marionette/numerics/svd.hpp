// Singular value decomposition, our own: one-sided Jacobi (Hestenes 1958; Demmel and Veselic 1992).
//
// A = U diag(s) V^T for a rows x cols row-major A, thin: k = min(rows, cols) singular values,
// U is rows x k and V is cols x k (both row-major), s is sorted descending and non-negative.
//
// Method: with B = A (rows >= cols) or B = A^T (rows < cols), so that B has k columns, plane
// rotations G(p, q, theta) are applied to pairs of columns of B until every pair is orthogonal:
//   alpha = |b_p|^2, beta = |b_q|^2, gamma = b_p . b_q,
//   zeta = (beta - alpha) / (2 gamma), t = sign(zeta) / (|zeta| + sqrt(1 + zeta^2)),
//   c = 1 / sqrt(1 + t^2), s = c t,  b_p <- c b_p - s b_q,  b_q <- s b_p + c b_q,
// and the same rotations accumulated into an orthogonal k x k matrix G. Then B G = W has
// orthogonal columns, s_j = |w_j| and W = Y diag(s), so B = Y diag(s) G^T: for B = A, U = Y and
// V = G; for B = A^T, U = G and V = Y. A pair counts as orthogonal when
// |gamma| <= kSvdOrthogonality * sqrt(alpha beta), which makes the relative accuracy of small
// singular values high (the reason to prefer one-sided Jacobi over bidiagonalisation here).
//
// Contract: svd() returns false if A holds a non-finite number (the outputs are then zero) or if
// the sweeps did not converge within kSvdMaxSweeps (the outputs are then still a usable, slightly
// less orthogonal decomposition). Columns of U and V are orthonormal, except that a column of the
// side computed from W (U when rows >= cols, V otherwise) whose singular value is exactly zero is
// zero. Nothing is allocated once `out` has seen the same sizes.
#pragma once

#include <vector>

namespace marionette {

// Rotations stop when every pair of columns is orthogonal to this relative tolerance (a few ulps).
constexpr double kSvdOrthogonality = 1e-15;
// Sweeps (each over all k(k-1)/2 pairs) before giving up; Jacobi converges quadratically, in
// well under 20 sweeps for the sizes IK produces.
constexpr int kSvdMaxSweeps = 60;

struct Svd {
  int rows = 0, cols = 0, k = 0;
  std::vector<double> u;  // rows x k, row-major
  std::vector<double> s;  // k, descending
  std::vector<double> v;  // cols x k, row-major
  int sweeps = 0;         // sweeps the last decomposition took
  // scratch
  std::vector<double> b, g;
  std::vector<int> order;
};

// Decomposes the rows x cols row-major `a` into `out` (see the contract above).
bool svd(const double* a, int rows, int cols, Svd& out);

}  // namespace marionette
