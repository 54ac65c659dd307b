// The linear algebra of one damped least-squares step (dls.hpp has the method around it), private
// to the kinematics layer. For the m x n Jacobian J (row-major, rows already scaled by their
// constraints' weights), the joint weights W = diag(w), the rows' wished motion dp and a damping
// per level, it writes dtheta and the step's predicted motion J dtheta.
//
// One level (no held rows, or only held ones), the smaller of two equivalent systems:
//   m <= n:  dtheta = W^-1 J^T y,  (G + d I) y = dp,  G = J W^-1 J^T            (m x m)
//   m >  n:  (J^T J + d W) dtheta = J^T dp                                      (n x n)
// Two levels (strict task priority [SS91, BB04]): rows h are held (level 1), rows p pulled
// (level 2, in the null space of level 1). With G's blocks G11 = G[h,h], C = G[p,h],
// G22 = G[p,p] and P1 = I - W^-1 J1^T G11^-1 J1 (the W-orthogonal projector onto the null space
// of the held rows):
//   level 1:  y1 = (G11 + d1 I)^-1 dp_h,  dtheta1 = W^-1 J1^T y1                 (damped DLS)
//   level 2:  B = J2 P1 = J2 - K^T J1,  K = G11^-1 C^T
//             S = B W^-1 B^T = G22 - C K - K^T C^T + K^T G11 K
//             y2 = (S + d2 I)^-1 (dp_p - C y1),  dtheta2 = W^-1 B^T y2
//             (over S's eigen-directions, without those of eigenvalue ~0: no room is left there)
//   dtheta = W^-1 J^T v,  v_h = y1 - K y2,  v_p = y2;   J dtheta = G v.
// Only m x m matrices and n-vectors are formed (memory O(n m)), except the n x n normal equations
// of a single level when n < m.
// G11^-1 is applied as (G11 + e I)^-1 with e = kNullSpaceRegularization * max diag(G11), then
// refined once (K += (G11 + e I)^-1 (C^T - G11 K)), so level 2 leaks into the held rows only at
// ~(e / sigma^2)^2 of its step where the held rows have rank, and stays bounded where they have
// not. Conflicting held rows (no pose meets them all) share their error by least squares: level 1
// is a damped least-squares solve of its own.
//
// Rest pull (the lowest level): with a pull z, dtheta += z - W^-1 J^T (G + e I)^-1 J z (once
// refined): z projected into the null space of every row, so it moves no constraint. Only on the
// m x m paths (the over-determined single level has no null space to speak of).
//
// [SS91] B. Siciliano and J.-J. E. Slotine, A general framework for managing multiple tasks in
//        highly redundant robotic systems, ICAR 1991.
// [BB04] P. Baerlocher and R. Boulic, An inverse kinematics architecture enforcing an arbitrary
//        number of strict priority levels, The Visual Computer 20(6), 2004.
#pragma once

#include <cmath>
#include <vector>

#include "marionette/numerics/svd.hpp"

namespace marionette {

// a . b over n entries; four partial sums let the additions overlap
inline double dot_n(const double* a, const double* b, int n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int k = 0;
  for (; k + 4 <= n; k += 4) {
    s0 += a[k] * b[k];
    s1 += a[k + 1] * b[k + 1];
    s2 += a[k + 2] * b[k + 2];
    s3 += a[k + 3] * b[k + 3];
  }
  for (; k < n; ++k) s0 += a[k] * b[k];
  return (s0 + s1) + (s2 + s3);
}

// whether all n entries are finite: a NaN or infinity anywhere makes their sum non-finite (four
// partial sums, as in dot_n)
inline bool all_finite(const double* a, int n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int k = 0;
  for (; k + 4 <= n; k += 4) {
    s0 += a[k];
    s1 += a[k + 1];
    s2 += a[k + 2];
    s3 += a[k + 3];
  }
  for (; k < n; ++k) s0 += a[k];
  return std::isfinite((s0 + s1) + (s2 + s3));
}

// out = v0 r0 + v1 r1 + v2 r2 over n entries (W^-1 J^T v for three rows). out aliases no row:
// restrict spares the run-time overlap checks GCC's vectorised loop would make (a good share of
// its cost at n = 7).
inline void combine_three_rows(const double* __restrict r0, const double* __restrict r1,
                               const double* __restrict r2, double v0, double v1, double v2, int n,
                               double* __restrict out) {
  for (int k = 0; k < n; ++k) out[k] = r0[k] * v0 + r1[k] * v1 + r2[k] * v2;
}

// out = A^T v for the m x n row-major A (n entries), row by row so that A is read in order
inline void transpose_times(const double* a, int m, int n, const double* v, double* out) {
  for (int k = 0; k < n; ++k) out[k] = 0.0;
  for (int r = 0; r < m; ++r) {
    const double* ar = a + static_cast<long>(r) * n;
    const double vr = v[r];
    for (int k = 0; k < n; ++k) out[k] += ar[k] * vr;
  }
}

// The rest pull's and the held level's projector use G + e I with e this fraction of G's largest
// diagonal entry: exact to ~1e-9 (1e-18 after the refinement) where the rows have rank, and never
// amplifying where they have not.
constexpr double kNullSpaceRegularization = 1e-9;
// The pulled level leaves out the directions of S = B W^-1 B^T whose eigenvalue is below this
// share of the pulled rows' largest G22 entry: the held rows leave them no room (their S is
// rounding), and they would only carry rounding, amplified by 1 / d2, into the held rows.
constexpr double kBlockedShare = 1e-10;

// Which of the two equivalent one-level systems to solve: the smaller (the solver's choice), or
// one of them on purpose (tests check that they agree). Two levels always take the m x m form.
enum class DlsPath { kSmaller, kRows, kColumns };

// One step's linear problem. Pointers are borrowed for the call.
struct DlsProblem {
  const double* jacobian = nullptr;  // m x n, row-major
  int m = 0, n = 0;
  const double* w = nullptr;      // n joint weights (> 0)
  const double* inv_w = nullptr;  // n, their inverses
  bool unit = true;               // every weight is 1 (w and inv_w are then not read)
  const double* dp = nullptr;     // m, the rows' wished motion
  const char* held = nullptr;     // m, nonzero for the held rows (level 1); nullptr: none
  double held_damping = 0.0;      // d1, the held level's damping
  double pulled_damping = 0.0;    // d2 (and d of a single level of pulled rows)
  const double* pull = nullptr;   // n, the rest pull z, or nullptr
  const double* gram = nullptr;   // m = 3, one level: J W^-1 J^T's six distinct entries, or null
  DlsPath path = DlsPath::kSmaller;
};

// The workspace and the solve of one step; allocates nothing once reserved for (m, n).
class DlsSystem {
 public:
  // Sizes the workspace for m rows and n columns (allocates only when they grow). The square
  // systems take m x m entries (n x n when forced to the column system: DlsPath::kColumns).
  void reserve(int m, int n, DlsPath path = DlsPath::kSmaller);
  // Writes dtheta (n) and J dtheta (m); false if a system is singular or dtheta is not finite.
  bool solve(const DlsProblem& p, double* dtheta, double* jd);
  // Whether the last solve formed an m x m system (false: the n x n normal equations).
  bool used_row_system() const { return row_system_; }
  // The number of held rows in the last solve.
  int held_rows() const { return held_count_; }
  // After a solve, m values mu such that (W^-1 J^T mu)_k is the first-order wish of a DOF k left
  // out of the solve (a DOF locked at a limit): how the rows' remaining error would move it, the
  // held rows' balancing forces included. One level: mu = dp - J dtheta (the residual); two
  // levels: mu_p = r_p, mu_h = r_h - K r_p, with r = dp - J dtheta and K = G11^-1 C^T.
  const double* multipliers() const { return mult_.data(); }
  // After a solve, per row: for a held row, K r_p, the pull the pulled level's remaining error
  // puts on it (how it would move that row if the row were let go, in the row's units); 0 for a
  // pulled row or a single level.
  const double* held_pull() const { return held_pull_.data(); }

 private:
  bool one_level(const DlsProblem& p, const double* jw, double damping, double* dtheta, double* jd);
  bool three_rows(const DlsProblem& p, const double* jw, double damping, double* dtheta,
                  double* jd);
  bool two_levels(const DlsProblem& p, const double* jw, double* dtheta, double* jd);
  // dtheta += z - W^-1 J^T (G + e I)^-1 J z and jd += its motion, for the undamped gram G (m x m)
  bool add_pull(const DlsProblem& p, const double* jw, const double* gram, double* dtheta,
                double* jd);

  bool row_system_ = true;
  int held_count_ = 0;
  std::vector<double> scaled_, gram_, a_, b_, k_, t_, x_, y_, z_, mult_, held_pull_;
  std::vector<int> pivots_, held_, pulled_;
  Svd svd_;
};

}  // namespace marionette
