// The linear algebra of one damped least-squares step: the maths is in dls_system.hpp.
//
// Costs for m rows and n DOF: forming G = J W^-1 J^T is m^2 n / 2 multiply-adds, the m x m
// solves m^3 / 3 each; dtheta = W^-1 J^T v is m n. The n x n path (m > n, one level) forms
// J^T J in m n^2 / 2.
#include "dls_system.hpp"

#include <algorithm>
#include <cmath>

#include "marionette/numerics/linalg.hpp"
#include "marionette/numerics/svd.hpp"

namespace marionette {
namespace {

// whether a single level is solved as the m x m system
bool rows_path(const DlsProblem& p) {
  return p.path == DlsPath::kSmaller ? p.m <= p.n : p.path == DlsPath::kRows;
}

}  // namespace

void DlsSystem::reserve(int m, int n, DlsPath path) {
  const std::size_t um = static_cast<std::size_t>(std::max(m, 0));
  const std::size_t un = static_cast<std::size_t>(std::max(n, 0));
  // every square system is at most m x m: the n x n one is formed only when n < m (or forced)
  const std::size_t square = path == DlsPath::kColumns ? std::max(um, un) : um;
  if (scaled_.size() < um * un) scaled_.resize(um * un);
  for (std::vector<double>* v : {&gram_, &b_, &k_, &t_})
    if (v->size() < um * um) v->resize(um * um);
  if (a_.size() < square * square) a_.resize(square * square);
  if (x_.size() < std::max(um, un)) x_.resize(std::max(um, un));
  for (std::vector<double>* v : {&y_, &z_, &mult_, &held_pull_})
    if (v->size() < um) v->resize(um);
  if (pivots_.size() < square) pivots_.resize(square);
  if (held_.size() < um) held_.resize(um);
  if (pulled_.size() < um) pulled_.resize(um);
}

bool DlsSystem::solve(const DlsProblem& p, double* dtheta, double* jd) {
  reserve(p.m, p.n, p.path);
  held_count_ = 0;
  if (p.held)
    for (int r = 0; r < p.m; ++r) held_count_ += p.held[r] != 0;
  // jw = J W^-1, the rows the m x m paths combine
  const double* jw = p.jacobian;
  const bool two = held_count_ > 0 && held_count_ < p.m;
  const bool row_system = two || rows_path(p);
  if (!p.unit && row_system) {
    const int n = p.n;
    for (int r = 0; r < p.m; ++r)
      for (int k = 0; k < n; ++k) scaled_[r * n + k] = p.jacobian[r * n + k] * p.inv_w[k];
    jw = scaled_.data();
  }
  if (two) return two_levels(p, jw, dtheta, jd);
  const double damping = held_count_ == p.m ? p.held_damping : p.pulled_damping;
  if (!one_level(p, jw, damping, dtheta, jd)) return false;
  for (int r = 0; r < p.m; ++r) mult_[r] = p.dp[r] - jd[r], held_pull_[r] = 0.0;
  return true;
}

bool DlsSystem::three_rows(const DlsProblem& p, const double* jw, double damping, double* dtheta,
                           double* jd) {
  const int n = p.n;
  const double *j0 = p.jacobian, *j1 = j0 + n, *j2 = j0 + 2 * n;
  const double *w0 = jw, *w1 = jw + n, *w2 = jw + 2 * n;
  double g00 = 0, g01 = 0, g02 = 0, g11 = 0, g12 = 0, g22 = 0;
  if (p.gram) {
    const double* g = p.gram;
    g00 = g[0], g01 = g[1], g02 = g[2], g11 = g[3], g12 = g[4], g22 = g[5];
  } else {
    // G = J W^-1 J^T: its six distinct entries in one pass over the columns
    for (int k = 0; k < n; ++k) {
      g00 += w0[k] * j0[k];
      g01 += w0[k] * j1[k];
      g02 += w0[k] * j2[k];
      g11 += w1[k] * j1[k];
      g12 += w1[k] * j2[k];
      g22 += w2[k] * j2[k];
    }
  }
  // y = (G + d I)^-1 dp; then J dtheta = G y = dp - d y, the step's predicted motion, for free
  const double a[6] = {g00 + damping, g01, g02, g11 + damping, g12, g22 + damping};
  double y[3] = {p.dp[0], p.dp[1], p.dp[2]};
  if (!ldlt_solve_3x3(a, y)) return false;
  for (int r = 0; r < 3; ++r) jd[r] = p.dp[r] - damping * y[r];

  const double* pull = p.pull;
  if (!pull) {
    // dtheta = W^-1 J^T y
    combine_three_rows(w0, w1, w2, y[0], y[1], y[2], n, dtheta);
    return all_finite(dtheta, n);
  }
  // null-space pull: dtheta = W^-1 J^T (y - u) + z, u = (G + e I)^-1 J z
  double u[3] = {0.0, 0.0, 0.0};
  for (int c = 0; c < n; ++c) {
    u[0] += j0[c] * pull[c];
    u[1] += j1[c] * pull[c];
    u[2] += j2[c] * pull[c];
  }
  const double e = kNullSpaceRegularization * std::max({g00, g11, g22});
  const double ge[6] = {g00 + e, g01, g02, g11 + e, g12, g22 + e};
  if (!ldlt_solve_3x3(ge, u)) return false;
  // J dtheta_null = J z - G u = e u
  for (int r = 0; r < 3; ++r) jd[r] += e * u[r];
  const double v0 = y[0] - u[0], v1 = y[1] - u[1], v2 = y[2] - u[2];
  for (int c = 0; c < n; ++c) dtheta[c] = w0[c] * v0 + w1[c] * v1 + w2[c] * v2 + pull[c];
  return all_finite(dtheta, n);
}

bool DlsSystem::one_level(const DlsProblem& p, const double* jw, double damping, double* dtheta,
                          double* jd) {
  const int m = p.m, n = p.n;
  const double* jac = p.jacobian;
  double* a = a_.data();
  double* x = x_.data();
  row_system_ = rows_path(p);
  if (row_system_) {
    if (m == 3) return three_rows(p, jw, damping, dtheta, jd);
    // under-determined: (J W^-1 J^T + d I) y = dp, dtheta = W^-1 J^T y
    double* g = gram_.data();
    for (int r = 0; r < m; ++r)
      for (int c = r; c < m; ++c) g[r * m + c] = g[c * m + r] = dot_n(jw + r * n, jac + c * n, n);
    for (int r = 0; r < m; ++r) {
      std::copy(g + r * m, g + r * m + m, a + r * m);
      a[r * m + r] += damping;
      x[r] = p.dp[r];
    }
    if (!lu_factor(a, m, pivots_.data())) return false;
    lu_solve(a, m, pivots_.data(), x);
    // J dtheta = J W^-1 J^T y = (A - d I) y = dp - d y: the step's predicted motion, for free
    for (int r = 0; r < m; ++r) jd[r] = p.dp[r] - damping * x[r];
    transpose_times(jw, m, n, x, dtheta);
    if (p.pull && !add_pull(p, jw, g, dtheta, jd)) return false;
    return all_finite(dtheta, n);
  }
  // over-determined: (J^T J + d W) dtheta = J^T dp, accumulated row by row of J
  std::fill(a, a + n * n, 0.0);
  std::fill(x, x + n, 0.0);
  for (int r = 0; r < m; ++r) {
    const double* jr = jac + r * n;
    for (int i = 0; i < n; ++i) {
      const double ji = jr[i];
      if (ji == 0.0) continue;
      double* ai = a + i * n;
      for (int j = i; j < n; ++j) ai[j] += ji * jr[j];
      x[i] += ji * p.dp[r];
    }
  }
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < i; ++j) a[i * n + j] = a[j * n + i];
    a[i * n + i] += damping * (p.unit ? 1.0 : p.w[i]);
  }
  if (!lu_factor(a, n, pivots_.data())) return false;
  lu_solve(a, n, pivots_.data(), x);
  std::copy(x, x + n, dtheta);
  for (int r = 0; r < m; ++r) jd[r] = dot_n(jac + r * n, dtheta, n);
  return all_finite(dtheta, n);
}

bool DlsSystem::two_levels(const DlsProblem& p, const double* jw, double* dtheta, double* jd) {
  const int m = p.m, n = p.n;
  const double* jac = p.jacobian;
  row_system_ = true;
  // the rows of each level
  int m1 = 0, m2 = 0;
  for (int r = 0; r < m; ++r) {
    if (p.held[r])
      held_[m1++] = r;
    else
      pulled_[m2++] = r;
  }
  const int* h = held_.data();
  const int* q = pulled_.data();
  // G = J W^-1 J^T, every row against every row
  double* g = gram_.data();
  for (int r = 0; r < m; ++r)
    for (int c = r; c < m; ++c) g[r * m + c] = g[c * m + r] = dot_n(jw + r * n, jac + c * n, n);
  const auto G = [&](int r, int c) { return g[r * m + c]; };

  // level 1: y1 = (G11 + d1 I)^-1 dp_h
  double* a = a_.data();
  double* y1 = y_.data();
  double biggest = 0.0;
  for (int i = 0; i < m1; ++i) {
    for (int j = 0; j < m1; ++j) a[i * m1 + j] = G(h[i], h[j]);
    a[i * m1 + i] += p.held_damping;
    y1[i] = p.dp[h[i]];
    biggest = std::max(biggest, G(h[i], h[i]));
  }
  if (!lu_factor(a, m1, pivots_.data())) return false;
  lu_solve(a, m1, pivots_.data(), y1);

  // K = G11^-1 C^T (m1 x m2, row-major), through (G11 + e I) and one refinement; T = G11 K
  double* k = k_.data();
  double* t = t_.data();
  double* col = x_.data();  // one column at a time
  std::fill(k, k + m1 * m2, 0.0);
  if (biggest > 0.0) {
    double* b = b_.data();
    const double e = kNullSpaceRegularization * biggest;
    for (int i = 0; i < m1; ++i) {
      for (int j = 0; j < m1; ++j) b[i * m1 + j] = G(h[i], h[j]);
      b[i * m1 + i] += e;
    }
    if (!lu_factor(b, m1, pivots_.data())) return false;
    for (int j = 0; j < m2; ++j) {
      for (int i = 0; i < m1; ++i) col[i] = G(h[i], q[j]);
      lu_solve(b, m1, pivots_.data(), col);
      for (int i = 0; i < m1; ++i) k[i * m2 + j] = col[i];
      // refinement: K += (G11 + e I)^-1 (C^T - G11 K)
      for (int i = 0; i < m1; ++i) {
        double s = G(h[i], q[j]);
        for (int l = 0; l < m1; ++l) s -= G(h[i], h[l]) * k[l * m2 + j];
        col[i] = s;
      }
      lu_solve(b, m1, pivots_.data(), col);
      for (int i = 0; i < m1; ++i) k[i * m2 + j] += col[i];
    }
  }
  for (int i = 0; i < m1; ++i)
    for (int j = 0; j < m2; ++j) {
      double s = 0.0;
      for (int l = 0; l < m1; ++l) s += G(h[i], h[l]) * k[l * m2 + j];
      t[i * m2 + j] = s;
    }

  // level 2: S = G22 - C K - K^T C^T + K^T T and r2 = dp_p - C y1 (into y2)
  double* y2 = z_.data();
  for (int i = 0; i < m2; ++i) {
    double r2 = p.dp[q[i]];
    for (int l = 0; l < m1; ++l) r2 -= G(q[i], h[l]) * y1[l];
    y2[i] = r2;
    for (int j = i; j < m2; ++j) {
      double s = G(q[i], q[j]);
      for (int l = 0; l < m1; ++l)
        s += -G(q[i], h[l]) * k[l * m2 + j] - G(q[j], h[l]) * k[l * m2 + i] +
             k[l * m2 + i] * t[l * m2 + j];
      a[i * m2 + j] = a[j * m2 + i] = s;
    }
  }
  // y2 = (S + d2 I)^-1 r2 over S's eigen-directions (its SVD: S is symmetric positive
  // semi-definite), leaving out those the held level blocks (eigenvalues at rounding level): 1 / d2
  // would amplify their rounding into a drift of the held rows
  // (a decomposition that missed the sweep cap is still usable: only a non-finite S fails)
  svd(a, m2, m2, svd_);
  if (!all_finite(svd_.s.data(), m2) || !all_finite(svd_.u.data(), m2 * m2)) return false;
  double biggest2 = 0.0;
  for (int i = 0; i < m2; ++i) biggest2 = std::max(biggest2, G(q[i], q[i]));
  const double blocked = kBlockedShare * biggest2;
  double* r2 = t_.data();  // t is no longer needed
  std::copy(y2, y2 + m2, r2);
  std::fill(y2, y2 + m2, 0.0);
  for (int j = 0; j < m2; ++j) {
    if (!(svd_.s[j] > blocked)) continue;
    double along = 0.0;
    for (int i = 0; i < m2; ++i) along += svd_.u[i * m2 + j] * r2[i];
    along /= svd_.s[j] + p.pulled_damping;
    for (int i = 0; i < m2; ++i) y2[i] += svd_.v[i * m2 + j] * along;
  }

  // v_h = y1 - K y2, v_p = y2; dtheta = W^-1 J^T v, J dtheta = G v
  double* v = x_.data();
  for (int i = 0; i < m1; ++i) {
    double s = y1[i];
    for (int j = 0; j < m2; ++j) s -= k[i * m2 + j] * y2[j];
    v[h[i]] = s;
  }
  for (int j = 0; j < m2; ++j) v[q[j]] = y2[j];
  transpose_times(jw, m, n, v, dtheta);
  for (int r = 0; r < m; ++r) jd[r] = dot_n(g + r * m, v, m);
  if (p.pull && !add_pull(p, jw, g, dtheta, jd)) return false;
  // the multipliers: mu_p = r_p, mu_h = r_h - K r_p (r = dp - J dtheta)
  for (int r = 0; r < m; ++r) mult_[r] = p.dp[r] - jd[r], held_pull_[r] = 0.0;
  for (int i = 0; i < m1; ++i) {
    double s = 0.0;
    for (int j = 0; j < m2; ++j) s += k[i * m2 + j] * (p.dp[q[j]] - jd[q[j]]);
    held_pull_[h[i]] = s;
    mult_[h[i]] -= s;
  }
  return all_finite(dtheta, n);
}

bool DlsSystem::add_pull(const DlsProblem& p, const double* jw, const double* gram, double* dtheta,
                         double* jd) {
  const int m = p.m, n = p.n;
  const double* z = p.pull;
  double biggest = 0.0;
  for (int r = 0; r < m; ++r) biggest = std::max(biggest, gram[r * m + r]);
  if (!(biggest > 0.0)) {
    // no row moves with any DOF: every direction is free
    for (int k = 0; k < n; ++k) dtheta[k] += z[k];
    return true;
  }
  // u = (G + e I)^-1 J z, refined once; dtheta += z - W^-1 J^T u, J dtheta += J z - G u
  const double e = kNullSpaceRegularization * biggest;
  double* b = b_.data();
  for (int r = 0; r < m; ++r) {
    std::copy(gram + r * m, gram + r * m + m, b + r * m);
    b[r * m + r] += e;
  }
  if (!lu_factor(b, m, pivots_.data())) return false;
  double* jz = y_.data();
  double* u = z_.data();
  double* res = t_.data();
  for (int r = 0; r < m; ++r) u[r] = jz[r] = dot_n(p.jacobian + r * n, z, n);
  lu_solve(b, m, pivots_.data(), u);
  for (int r = 0; r < m; ++r) res[r] = jz[r] - dot_n(gram + r * m, u, m);
  lu_solve(b, m, pivots_.data(), res);
  for (int r = 0; r < m; ++r) u[r] += res[r];
  for (int r = 0; r < m; ++r) jd[r] += jz[r] - dot_n(gram + r * m, u, m);
  for (int k = 0; k < n; ++k) {
    double s = 0.0;
    for (int r = 0; r < m; ++r) s += jw[r * n + k] * u[r];
    dtheta[k] += z[k] - s;
  }
  return true;
}

}  // namespace marionette
