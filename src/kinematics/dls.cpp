// Damped least-squares IK step and solve; the math and the safeguards are described in dls.hpp.
//
// The step is the hot path of the window (several per frame) and allocates nothing once its
// workspace is sized. Its cost is forward kinematics + the constraint Jacobian + the small system:
//   M <= N: A = J W^-1 J^T + d I (M x M), y = A^-1 dp, dtheta = W^-1 J^T y
//   M >  N: A = J^T J + d W (N x N),      dtheta = A^-1 J^T dp
#include "marionette/kinematics/dls.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "limit_locking.hpp"

namespace marionette {
namespace {

// Guard (Levenberg-Marquardt with Nielsen's damping update): after an accepted step with gain
// ratio rho = actual / predicted error reduction, the extra damping is multiplied by
// max(1/3, 1 - (2 rho - 1)^3); after an undone step by nu, and nu doubles. It stays within
// [1, kMaxDampingScale] times the user's delta.
constexpr double kMinDampingShrink = 1.0 / 3.0;
constexpr double kInitialDampingGrowth = 2.0;
constexpr double kMaxDampingScale = 1e12;
// solve() lets the guard take the damping below the user's delta, down to this factor, so that a
// batch solve converges fast even at singular poses (Levenberg-Marquardt's lambda -> 0); the
// interactive step keeps delta as a floor (the user's choice of smoothness).
constexpr double kSolveMinDampingScale = 1e-6;
// solve() with restarts: an attempt whose residual has not fallen by kStallImprovement (relative)
// within kStallWindow steps has stalled and is abandoned for a new seed; the clock is read every
// kClockEvery steps.
constexpr int kStallWindow = 50;
constexpr double kStallImprovement = 0.01;
constexpr int kClockEvery = 16;
// Rest pull: the null-space projector uses J W^-1 J^T + e I with e this fraction of its largest
// diagonal entry: exact to ~1e-9 where J has rank, and never amplifying where it has not.
constexpr double kNullSpaceRegularization = 1e-9;

// a . b over n entries; four partial sums let the additions overlap
inline double dot(const double* a, const double* b, int n) {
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
// partial sums, as in dot)
inline bool is_finite(const double* a, int n) {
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

// whether any constraint weighs other than 1 (only then are there row weights to apply)
inline bool has_weights(const Constraints& c) {
  bool weighted = c.com.enabled && c.com.weight != 1.0;
  for (const Pin& pin : c.pins) weighted = weighted || pin.weight != 1.0;
  for (const OrientationPin& o : c.orientations) weighted = weighted || o.weight != 1.0;
  return weighted;
}

}  // namespace

DlsSolver::DlsSolver(const Skeleton& skeleton) : Solver(skeleton) {
  weights_changed();
  std::vector<double> rest(static_cast<std::size_t>(skeleton.dof_count()), 0.0);
  clamp_to_limits(skeleton, rest);
  set_rest_pose(std::move(rest));
}

void DlsSolver::set_rest_pose(std::vector<double> q) {
  rest_ = std::move(q);
}

void DlsSolver::weights_changed() {
  inv_weights_.resize(weights_.size());
  unit_weights_ = true;
  for (std::size_t k = 0; k < weights_.size(); ++k) {
    inv_weights_[k] = 1.0 / weights_[k];
    unit_weights_ = unit_weights_ && weights_[k] == 1.0;
  }
}

void DlsSolver::size_workspace(int m, int n) {
  const std::size_t um = static_cast<std::size_t>(m), un = static_cast<std::size_t>(n);
  const std::size_t big = static_cast<std::size_t>(std::max(m, n));
  error_.resize(um);
  dp_.resize(um);
  jd_.resize(um);
  row_weight_.resize(um);
  jacobian_.resize(um * un);
  scaled_.resize(um * un);
  compact_.resize(um * un);
  system_.resize(big * big);
  rhs_.resize(big);
  pivots_.resize(big);
  dtheta_.resize(un);
  q_before_.resize(un);
  compact_w_.resize(un);
  compact_inv_w_.resize(un);
  compact_dtheta_.resize(un);
  compact_pull_.resize(un);
  gram_.resize(um * um);
  null_rhs_.resize(um);
  pull_.resize(un);
  locked_.resize(un);
  free_.reserve(un);
  ws_rows_ = m;
  ws_dof_ = n;
}

double DlsSolver::squared_error(int rows) const {
  return dot(error_.data(), error_.data(), rows);
}

double DlsSolver::errors(const Pose& pose, bool one_pin) {
  if (!one_pin) return constraint_errors(skeleton_, pose, constraints_, error_.data());
  // constraint_errors written out for one pin: on a short chain the call and its loops over the
  // three kinds of constraint cost as much as the error itself
  const Pin& pin = constraints_.pins[0];
  const Vec3 e = pin.target - point_world(pose, pin.link, pin.p_body);
  error_[0] = e.x, error_[1] = e.y, error_[2] = e.z;
  return std::sqrt(std::max(0.0, dot(e, e)));  // as constraint_errors: a NaN error counts as 0
}

bool DlsSolver::solve_three_rows(const double* jac, const double* jw, int n, double damping,
                                 const double* pull, const double* gram, double* dtheta) {
  const double *j0 = jac, *j1 = jac + n, *j2 = jac + 2 * n;
  const double *w0 = jw, *w1 = jw + n, *w2 = jw + 2 * n;
  double g00 = 0, g01 = 0, g02 = 0, g11 = 0, g12 = 0, g22 = 0;
  if (gram) {
    g00 = gram[0], g01 = gram[1], g02 = gram[2], g11 = gram[3], g12 = gram[4], g22 = gram[5];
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
  double y[3] = {dp_[0], dp_[1], dp_[2]};
  if (!ldlt_solve_3x3(a, y)) return false;
  for (int r = 0; r < 3; ++r) jd_[r] = dp_[r] - damping * y[r];
  jd_valid_ = true;

  if (!pull) {
    // dtheta = W^-1 J^T y
    combine_three_rows(w0, w1, w2, y[0], y[1], y[2], n, dtheta);
    return is_finite(dtheta, n);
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
  for (int r = 0; r < 3; ++r) jd_[r] += e * u[r];
  const double v0 = y[0] - u[0], v1 = y[1] - u[1], v2 = y[2] - u[2];
  for (int c = 0; c < n; ++c) dtheta[c] = w0[c] * v0 + w1[c] * v1 + w2[c] * v2 + pull[c];
  return is_finite(dtheta, n);
}

bool DlsSolver::solve_dense(const double* jac, int m, int n, const double* w, const double* inv_w,
                            bool unit, double damping, const double* pull, const double* gram,
                            double* dtheta) {
  double* a = system_.data();
  double* x = rhs_.data();
  if (m <= n) {
    // under-determined: (J W^-1 J^T + d I) y = dp, dtheta = W^-1 J^T y; jw = J W^-1
    const double* jw = jac;
    if (!unit) {
      for (int r = 0; r < m; ++r)
        for (int k = 0; k < n; ++k) scaled_[r * n + k] = jac[r * n + k] * inv_w[k];
      jw = scaled_.data();
    }
    if (m == 3) return solve_three_rows(jac, jw, n, damping, pull, gram, dtheta);
    for (int r = 0; r < m; ++r)
      for (int c = r; c < m; ++c) a[r * m + c] = a[c * m + r] = dot(jw + r * n, jac + c * n, n);
    if (pull) std::copy(a, a + m * m, gram_.begin());  // J W^-1 J^T, before damping
    for (int r = 0; r < m; ++r) a[r * m + r] += damping, x[r] = dp_[r];
    if (!lu_factor(a, m, pivots_.data())) return false;
    lu_solve(a, m, pivots_.data(), x);
    // J dtheta = J W^-1 J^T y = (A - d I) y = dp - d y: the step's predicted motion, for free
    for (int r = 0; r < m; ++r) jd_[r] = dp_[r] - damping * x[r];
    jd_valid_ = true;
    for (int k = 0; k < n; ++k) {
      double s = 0.0;
      for (int r = 0; r < m; ++r) s += jw[r * n + k] * x[r];
      dtheta[k] = s;
    }
    if (pull) {
      // null-space pull: dtheta += z - W^-1 J^T (J W^-1 J^T + e I)^-1 J z
      double* g = gram_.data();
      double biggest = 0.0;
      for (int r = 0; r < m; ++r) biggest = std::max(biggest, g[r * m + r]);
      const double e = kNullSpaceRegularization * biggest;
      std::vector<double>& jz = null_rhs_;  // J z, then y
      for (int r = 0; r < m; ++r) g[r * m + r] += e, jz[r] = dot(jac + r * n, pull, n);
      if (!lu_factor(g, m, pivots_.data())) return false;
      lu_solve(g, m, pivots_.data(), jz.data());
      for (int k = 0; k < n; ++k) {
        double s = 0.0;
        for (int r = 0; r < m; ++r) s += jw[r * n + k] * jz[r];
        dtheta[k] += pull[k] - s;
      }
      // J dtheta_null = J z - J W^-1 J^T y = e y
      for (int r = 0; r < m; ++r) jd_[r] += e * jz[r];
    }
  } else {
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
        x[i] += ji * dp_[r];
      }
    }
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < i; ++j) a[i * n + j] = a[j * n + i];
      a[i * n + i] += damping * w[i];
    }
    if (!lu_factor(a, n, pivots_.data())) return false;
    lu_solve(a, n, pivots_.data(), x);
    std::copy(x, x + n, dtheta);
    jd_valid_ = false;
  }
  return is_finite(dtheta, n);
}

bool DlsSolver::solve_free(std::span<const int> free, double damping) {
  // the free DOF's columns, weights and pull, compacted
  const int n = skeleton_.dof_count();
  const int m = ws_rows_;
  const int nf = static_cast<int>(free.size());
  bool unit = true;
  for (int f = 0; f < nf; ++f) {
    const int k = free[f];
    for (int r = 0; r < m; ++r)
      compact_[r * nf + f] = jacobian_[static_cast<std::size_t>(r * n + k)];
    compact_w_[f] = weights_[k];
    compact_inv_w_[f] = inv_weights_[k];
    compact_pull_[f] = pull_[k];
    unit = unit && weights_[k] == 1.0;
  }
  const bool pull = settings_.rest_pull > 0.0;
  if (!solve_dense(compact_.data(), m, nf, compact_w_.data(), compact_inv_w_.data(), unit, damping,
                   pull ? compact_pull_.data() : nullptr, nullptr, compact_dtheta_.data()))
    return false;
  for (int f = 0; f < nf; ++f) dtheta_[free[f]] = compact_dtheta_[f];
  return true;
}

double DlsSolver::step(Pose& pose) {
  const int n = skeleton_.dof_count();
  const int m = constraints_.rows();
  if (m != ws_rows_ || n != ws_dof_) size_workspace(m, n);
  last_step_ = StepInfo{};
  last_step_.rows = m;
  last_joint_step_ = 0.0;
  if (m == 0 || n == 0) return 0.0;

  // errors (weighted by their constraints' weights from here on), and dp scaled down so that no
  // constraint asks for more than the per-step cap (three rows and a pin: that pin alone)
  const bool one_pin = m == 3 && constraints_.pins.size() == 1;
  const double worst = errors(pose, one_pin);
  const bool weighted_rows =
      has_weights(constraints_) && constraint_row_weights(constraints_, row_weight_.data());
  if (weighted_rows)
    for (int r = 0; r < m; ++r) error_[r] *= row_weight_[r];
  const double error2 = squared_error(m);
  const double cap = target_step_cap();
  const double dp_scale = worst > cap ? cap / worst : 1.0;
  for (int i = 0; i < m; ++i) dp_[i] = error_[i] * dp_scale;
  // the Jacobian; for one pin and unit joint weights its pass also sums the 3 x 3 J J^T
  const double* gram = nullptr;
  if (one_pin && m <= n && unit_weights_ && constraints_.held.empty()) {
    const Pin& pin = constraints_.pins[0];
    point_jacobian(skeleton_, pose, pin.link, pin.p_body, jacobian_.data(), pin_gram_);
    gram = pin_gram_;
  } else {
    constraint_jacobian(skeleton_, pose, constraints_, com_scratch_, jacobian_.data());
  }
  if (weighted_rows) {
    for (int r = 0; r < m; ++r)
      for (int k = 0; k < n; ++k) jacobian_[static_cast<std::size_t>(r * n + k)] *= row_weight_[r];
    // one pin: all three rows carry its weight w, and J J^T scales by w^2
    if (gram)
      for (double& g : pin_gram_) g *= row_weight_[0] * row_weight_[0];
  }

  // the rest pull's wish, z = g (q_rest - q)
  const bool pull = settings_.rest_pull > 0.0;
  if (pull)
    for (int k = 0; k < n; ++k)
      pull_[k] = constraints_.is_held(k) ? 0.0 : settings_.rest_pull * (rest_[k] - pose.q[k]);

  // solve over every DOF; if that crosses a limit, lock those DOF and re-solve for the rest
  const double damping = settings_.damping * damping_scale_;
  last_step_.free_dof = n;
  last_step_.under_determined = m <= n;
  bool solved = gram ? solve_three_rows(jacobian_.data(), jacobian_.data(), n, damping,
                                        pull ? pull_.data() : nullptr, gram, dtheta_.data())
                     : solve_dense(jacobian_.data(), m, n, weights_.data(), inv_weights_.data(),
                                   unit_weights_, damping, pull ? pull_.data() : nullptr, nullptr,
                                   dtheta_.data());
  if (solved && settings_.respect_limits) {
    const LimitLocking locking = lock_at_limits(
        skeleton_, pose.q.data(), jacobian_.data(), m, dp_.data(), dtheta_.data(), locked_, free_,
        [&](std::span<const int> free) { return solve_free(free, damping); });
    if (locking.locked > 0) {
      last_step_.locked = locking.locked;
      last_step_.free_dof = n - locking.locked;
      last_step_.under_determined = m <= last_step_.free_dof;
      jd_valid_ = false;  // locked DOF moved by other amounts than the solve's
    }
    solved = locking.solved;
  }
  if (!solved) {
    // singular even with damping: stay put and damp harder next time
    reject_step();
    return worst;
  }

  // cap the joint step; predict the error reduction of the linearised model for the gain ratio
  double biggest = 0.0;
  for (int k = 0; k < n; ++k) biggest = std::max(biggest, std::abs(dtheta_[k]));
  const double max_step = joint_step_cap();
  const double shrink = biggest > max_step ? max_step / biggest : 1.0;
  if (!jd_valid_)
    for (int r = 0; r < m; ++r)
      jd_[r] = dot(jacobian_.data() + static_cast<std::size_t>(r) * n, dtheta_.data(), n);
  double predicted = 0.0;  // |e|^2 - |e - J dtheta|^2
  for (int r = 0; r < m; ++r) {
    const double jd = shrink * jd_[r];
    predicted += jd * (2.0 * error_[r] - jd);
  }

  // apply the step and redo forward kinematics
  double* q = pose.q.data();
  for (int k = 0; k < n; ++k) {
    q_before_[k] = q[k];
    q[k] += shrink * dtheta_[k];
  }
  if (settings_.respect_limits && !skeleton_.limited_dofs().empty())
    clamp_to_limits(skeleton_, pose.q);
  if (!skeleton_.rotation_vector_joints().empty()) recentre_rotations(skeleton_, pose.q);
  forward_kinematics(skeleton_, pose);
  const double reached = errors(pose, one_pin);
  if (weighted_rows)
    for (int r = 0; r < m; ++r) error_[r] *= row_weight_[r];
  const double actual = error2 - squared_error(m);

  // guard: never accept a step that does not reduce the error (while it is above the tolerance:
  // below it, the rest pull may trade a little of it)
  if (settings_.adaptive_damping) {
    if (!(actual > 0.0) && reached > settings_.tolerance) {
      std::copy(q_before_.begin(), q_before_.end(), pose.q.begin());
      forward_kinematics(skeleton_, pose);
      reject_step();
      return worst;
    }
    const double rho = predicted > 0.0 ? actual / predicted : 1.0;
    const double t = 2.0 * rho - 1.0;
    damping_scale_ =
        std::max(min_damping_scale_, damping_scale_ * std::max(kMinDampingShrink, 1.0 - t * t * t));
    damping_growth_ = kInitialDampingGrowth;
  }
  last_step_.accepted = true;
  last_step_.max_joint_step = shrink * biggest;
  last_joint_step_ = last_step_.max_joint_step;
  return reached;
}

void DlsSolver::reject_step() {
  damping_scale_ = std::min(damping_scale_ * damping_growth_, kMaxDampingScale);
  damping_growth_ = std::min(damping_growth_ * 2.0, kMaxDampingScale);
}

SolveResult DlsSolver::solve_once(Pose& pose, int max_iterations,
                                  const Clock::time_point* deadline) {
  SolveResult result;
  damping_scale_ = 1.0;
  damping_growth_ = kInitialDampingGrowth;
  result.residual = residual(pose);
  int still = 0;
  double window_start = result.residual;  // residual at the start of the stall window
  while (result.residual > settings_.tolerance && result.iterations < max_iterations) {
    result.residual = step(pose);
    ++result.iterations;
    if (settled(last_joint_step_, still)) break;
    if (deadline) {
      // stalled (too little progress to be worth the time), or out of time
      if (result.iterations % kStallWindow == 0) {
        if (result.residual > (1.0 - kStallImprovement) * window_start) break;
        window_start = result.residual;
      }
      if (result.iterations % kClockEvery == 0 && Clock::now() >= *deadline) break;
    }
  }
  result.converged = result.residual <= settings_.tolerance;
  return result;
}

void DlsSolver::randomize(std::vector<double>& q) {
  // xorshift32: small, fast and the same on every platform
  const auto uniform = [this](double lo, double hi) {
    rng_state_ ^= rng_state_ << 13;
    rng_state_ ^= rng_state_ >> 17;
    rng_state_ ^= rng_state_ << 5;
    return lo + (hi - lo) * (static_cast<double>(rng_state_) / 4294967296.0);
  };
  for (int k = 0; k < skeleton_.dof_count(); ++k) {
    const double lo = skeleton_.lower(k), hi = skeleton_.upper(k);
    if (constraints_.is_held(k)) continue;  // held DOF stay
    if (std::isfinite(lo) && std::isfinite(hi)) {
      q[k] = uniform(lo, hi);
    } else if (skeleton_.dof_is_rotation(k)) {
      q[k] = std::clamp(uniform(-kPi, kPi), lo, hi);
    }  // an unlimited slide (a free root's translation) keeps its value
  }
}

SolveResult DlsSolver::solve(Pose& pose) {
  const bool restarts = settings_.restarts && settings_.budget_ms > 0.0;
  // for the solve only: damping may fall below delta (restored on every return)
  struct Floor {
    double& value;
    ~Floor() { value = 1.0; }
  } floor{min_damping_scale_};
  min_damping_scale_ = kSolveMinDampingScale;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double, std::milli>(settings_.budget_ms));
  SolveResult best = solve_once(pose, settings_.max_iterations, restarts ? &deadline : nullptr);
  if (best.converged || !restarts) return best;

  // stalled: random restarts within the time budget, keeping the best pose; max_iterations caps
  // the steps of all attempts together
  std::vector<double> best_q = pose.q;
  int iterations = best.iterations, attempts = 1;
  while (Clock::now() < deadline && iterations < settings_.max_iterations) {
    randomize(pose.q);
    forward_kinematics(skeleton_, pose);
    const SolveResult r = solve_once(pose, settings_.max_iterations - iterations, &deadline);
    iterations += r.iterations;
    ++attempts;
    if (r.residual < best.residual) {
      best = r;
      best_q = pose.q;
    }
    if (r.converged) break;
  }
  if (pose.q != best_q) {
    pose.q = best_q;
    forward_kinematics(skeleton_, pose);
  }
  best.iterations = iterations;
  best.attempts = attempts;
  return best;
}

}  // namespace marionette
