// Damped least-squares IK step and solve; the method and its safeguards are described in
// dls.hpp, the linear algebra of one step (both priority levels, the rest pull) in dls_system.hpp.
//
// The step is the hot path of the window (several per frame) and allocates nothing once its
// workspace is sized. Its cost is forward kinematics + the constraint Jacobian + the small system:
//   M <= N, or two levels: G = J W^-1 J^T (M x M) and its solves, dtheta = W^-1 J^T v
//   M >  N, one level:     A = J^T J + d W (N x N),  dtheta = A^-1 J^T dp
#include "marionette/kinematics/dls.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "dls_system.hpp"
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
// The joint limits' active set: at most this many rounds of locking and freeing DOF per step; a
// locked DOF is freed when the residual pulls it inward by more than kReleaseWish (radians, or
// metres for a slide, of first-order wish).
constexpr int kLimitPasses = 12;
constexpr double kReleaseWish = 1e-12;
// A step counts as correcting the held level when it takes at least this share off its squared
// error (rounding moves it by far less).
constexpr double kHeldProgress = 1e-3;
// solve() lets the guard take the damping below the user's delta, down to this factor, so that a
// batch solve converges fast even at singular poses (Levenberg-Marquardt's lambda -> 0); the
// interactive step keeps delta as a floor (the user's choice of smoothness).
constexpr double kSolveMinDampingScale = 1e-6;
// solve() with restarts: an attempt whose residual has not fallen by kStallImprovement (relative)
// within kStallWindow steps has stalled and is abandoned for a new seed; with a time budget the
// clock is read every kClockEvery steps.
constexpr int kStallWindow = 50;
// The held level's damping may fall to this factor of delta even in step(): delta is the user's
// choice of smoothness for what is pulled, a held point must not lag (it is a hard constraint);
// the guard raises it again where the held rows' own correction fails (near a singularity).
constexpr double kHeldMinDampingScale = 1e-3;
// Comparing restarts, a held level this close counts as met (metres): an attempt cut short with
// its held points a micrometre off loses to one that holds them.
constexpr double kHeldMet = 1e-9;
constexpr double kStallImprovement = 0.01;
constexpr int kClockEvery = 16;

// whether any constraint weighs other than 1 (only then are there row weights to apply)
inline bool has_weights(const Constraints& c) {
  bool weighted = c.com.enabled && c.com.weight != 1.0;
  for (const Pin& pin : c.pins) weighted = weighted || pin.weight != 1.0;
  for (const OrientationPin& o : c.orientations) weighted = weighted || o.weight != 1.0;
  return weighted;
}

}  // namespace

DlsSolver::DlsSolver(const Skeleton& skeleton)
    : Solver(skeleton), system_(std::make_unique<DlsSystem>()) {
  weights_changed();
  std::vector<double> rest(static_cast<std::size_t>(skeleton.dof_count()), 0.0);
  clamp_to_limits(skeleton, rest);
  set_rest_pose(std::move(rest));
}

DlsSolver::~DlsSolver() = default;

std::span<const double> DlsSolver::held_pull() const {
  if (ws_rows_ <= 0 || constraints_.rows() != ws_rows_) return {};
  return {system_->held_pull(), static_cast<std::size_t>(ws_rows_)};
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
  // O(N M) in all: no N x N matrix (dls_system.hpp)
  const std::size_t um = static_cast<std::size_t>(m), un = static_cast<std::size_t>(n);
  for (std::vector<double>* v : {&error_, &dp_, &jd_, &row_weight_, &compact_jd_}) v->resize(um);
  held_.resize(um);
  jacobian_.resize(um * un);
  compact_.resize(um * un);
  for (std::vector<double>* v : {&dtheta_, &q_before_, &compact_w_, &compact_inv_w_,
                                 &compact_dtheta_, &compact_pull_, &pull_})
    v->resize(un);
  locked_.resize(un);
  free_.reserve(un);
  system_->reserve(m, n);
  ws_rows_ = m;
  ws_dof_ = n;
}

void DlsSolver::squared_errors(int rows, double& held, double& pulled) const {
  held = 0.0;
  if (held_rows_ == 0) {
    pulled = dot_n(error_.data(), error_.data(), rows);
    return;
  }
  pulled = 0.0;
  for (int r = 0; r < rows; ++r) (held_[r] ? held : pulled) += error_[r] * error_[r];
}

double DlsSolver::errors(const Pose& pose, bool one_pin) {
  if (!one_pin) return constraint_errors(skeleton_, pose, constraints_, error_.data());
  // constraint_errors written out for one pin: on a short chain the call and its loops over the
  // three kinds of constraint cost as much as the error itself
  const Pin& pin = constraints_.pins[0];
  const Vec3 e = pin.target - point_world(pose, pin.link, pin.p_body);
  error_[0] = e.x, error_[1] = e.y, error_[2] = e.z;
  const double e2 = dot(e, e);
  return e2 == e2 ? std::sqrt(e2) : INFINITY;  // as constraint_errors: NaN counts as +infinity
}

void DlsSolver::level_settings(DlsProblem& p, double damping) const {
  p.m = ws_rows_;
  p.dp = dp_.data();
  p.held = held_rows_ > 0 ? held_.data() : nullptr;
  p.held_damping = settings_.damping * held_scale_;
  p.pulled_damping = damping;
}

bool DlsSolver::solve_all(double damping, const double* gram) {
  DlsProblem p;
  level_settings(p, damping);
  p.jacobian = jacobian_.data();
  p.n = ws_dof_;
  p.w = weights_.data();
  p.inv_w = inv_weights_.data();
  p.unit = unit_weights_;
  p.pull = settings_.rest_pull > 0.0 ? pull_.data() : nullptr;
  p.gram = gram;
  return system_->solve(p, dtheta_.data(), jd_.data());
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
  DlsProblem p;
  level_settings(p, damping);
  p.jacobian = compact_.data();
  p.n = nf;
  p.w = compact_w_.data();
  p.inv_w = compact_inv_w_.data();
  p.unit = unit;
  p.pull = settings_.rest_pull > 0.0 ? compact_pull_.data() : nullptr;
  if (!system_->solve(p, compact_dtheta_.data(), compact_jd_.data())) return false;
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
  if (m == 0) return 0.0;
  // constraints that cannot be solved (a non-finite target...) are refused: the pose stays
  if (!constraint_problem(skeleton_, constraints_).empty()) return INFINITY;

  // errors, per level; with no DOF nothing moves, and the residual is what it is
  const bool one_pin = m == 3 && constraints_.pins.size() == 1;
  const double worst = errors(pose, one_pin);
  if (n == 0) return worst;
  held_rows_ = constraints_.any_held() ? constraint_row_levels(constraints_, held_.data()) : 0;
  last_step_.held_rows = held_rows_;
  // dp: each level's errors scaled down so that none of its constraints asks for more than the
  // per-step cap (three rows and a pin: that pin alone); then everything weighted by the
  // constraints' weights
  const double cap = target_step_cap();
  const auto shrink_to_cap = [cap](double e) { return e > cap ? cap / e : 1.0; };
  if (held_rows_ == 0) {
    const double scale = shrink_to_cap(worst);
    for (int r = 0; r < m; ++r) dp_[r] = error_[r] * scale;
  } else {
    const LevelErrors level = level_errors(constraints_, error_.data());
    const double held_scale = shrink_to_cap(level.held), pulled_scale = shrink_to_cap(level.pulled);
    for (int r = 0; r < m; ++r) dp_[r] = error_[r] * (held_[r] ? held_scale : pulled_scale);
  }
  const bool weighted_rows =
      has_weights(constraints_) && constraint_row_weights(constraints_, row_weight_.data());
  if (weighted_rows)
    for (int r = 0; r < m; ++r) error_[r] *= row_weight_[r], dp_[r] *= row_weight_[r];
  double held_before = 0.0, pulled_before = 0.0;
  squared_errors(m, held_before, pulled_before);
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

  // the rest pull's wish, z = g (q_rest - q) (held DOF still), tempered by the guard's extra
  // damping: a step undone for growing the error is retried with less of it too, else the
  // null-space motion's second-order effect alone can keep every step undone (the telescope's hook
  // dragged: stuck for good at a damping factor of 1e12)
  const bool pull = settings_.rest_pull > 0.0;
  if (pull) {
    const double gain = settings_.rest_pull / std::max(1.0, damping_scale_);
    for (int k = 0; k < n; ++k)
      pull_[k] = constraints_.is_held(k) ? 0.0 : gain * (rest_[k] - pose.q[k]);
  }

  // solve over every DOF; if that crosses a limit, lock those DOF and re-solve for the rest
  const double damping = settings_.damping * damping_scale_;
  last_step_.free_dof = n;
  bool solved = solve_all(damping, gram);
  last_step_.under_determined = system_->used_row_system();
  bool jd_valid = true;  // jd_ holds J dtheta
  if (solved && settings_.respect_limits &&
      crosses_limit(skeleton_, pose.q.data(), dtheta_.data())) {
    last_step_.locked = limit_active_set(pose, damping, solved);
    last_step_.free_dof = n - last_step_.locked;
    last_step_.under_determined = system_->used_row_system();
    jd_valid = false;  // locked DOF moved by other amounts than the solve's
  }
  if (!solved) {
    // singular even with damping: stay put and damp harder next time
    reject_step(true);
    return worst;
  }

  // cap the joint step; predict the merit's decrease under the linearised model for the gain ratio
  double biggest = 0.0;
  for (int k = 0; k < n; ++k) biggest = std::max(biggest, std::abs(dtheta_[k]));
  const double max_step = joint_step_cap();
  const double shrink = biggest > max_step ? max_step / biggest : 1.0;
  if (!jd_valid)
    for (int r = 0; r < m; ++r)
      jd_[r] = dot_n(jacobian_.data() + static_cast<std::size_t>(r) * n, dtheta_.data(), n);
  double predicted = 0.0;  // |e_p|^2 - |e_p - J_p dtheta|^2, the pulled rows (or all of one level)
  for (int r = 0; r < m; ++r) {
    if (held_rows_ > 0 && held_[r]) continue;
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
  double held_after = 0.0, pulled_after = 0.0;
  squared_errors(m, held_after, pulled_after);
  const double actual = pulled_before - pulled_after;

  // guard, held level first: the held error may not grow (beyond the slack a pulled step may
  // take), and the step must reduce the pulled error or correct the held one; while the error is
  // within the tolerance anything goes (the rest pull may trade a little of it)
  if (settings_.adaptive_damping) {
    const double slack = held_rows_ > 0 ? kHeldSlack * kHeldSlack : 0.0;
    const bool held_kept = held_after <= std::max(held_before, slack);
    const bool held_corrected =
        held_before > kHeldFloor * kHeldFloor && held_after < (1.0 - kHeldProgress) * held_before;
    if (!(held_kept && (actual > 0.0 || held_corrected)) && reached > settings_.tolerance) {
      std::copy(q_before_.begin(), q_before_.end(), pose.q.begin());
      forward_kinematics(skeleton_, pose);
      // the held level is damped harder only when its own correction failed, not when the
      // pulled level's step drifted it past the slack
      reject_step(!held_kept && held_before > slack);
      return worst;
    }
    const double rho = predicted > 0.0 ? actual / predicted : 1.0;
    const double t = 2.0 * rho - 1.0;
    damping_scale_ =
        std::max(min_damping_scale_, damping_scale_ * std::max(kMinDampingShrink, 1.0 - t * t * t));
    held_scale_ = std::max(std::min(min_damping_scale_, kHeldMinDampingScale),
                           held_scale_ * kMinDampingShrink);
    damping_growth_ = kInitialDampingGrowth;
  }
  last_step_.accepted = true;
  last_step_.max_joint_step = shrink * biggest;
  last_joint_step_ = last_step_.max_joint_step;
  return reached;
}

int DlsSolver::limit_active_set(const Pose& pose, double damping, bool& solved) {
  const int n = skeleton_.dof_count(), m = ws_rows_;
  const double* q = pose.q.data();
  const double* jac = jacobian_.data();
  locked_.assign(static_cast<std::size_t>(n), 0);
  int locked = 0;
  for (int pass = 0; pass < kLimitPasses; ++pass) {
    // free again a locked DOF that the last solve's remaining error pulls back inside (its
    // multiplier has the wrong sign: holding it at the limit costs error; dls_system.hpp)
    int freed = 0;
    if (pass > 0) {
      const double* mu = system_->multipliers();
      for (int k : skeleton_.limited_dofs()) {
        if (!locked_[k]) continue;
        double wish = 0.0;
        for (int r = 0; r < m; ++r) wish += jac[r * n + k] * mu[r];
        wish *= inv_weights_[k];
        const double at = q[k] + dtheta_[k];
        const bool inward = (at <= skeleton_.lower(k) && wish > kReleaseWish) ||
                            (at >= skeleton_.upper(k) && wish < -kReleaseWish);
        if (!inward) continue;
        for (int r = 0; r < m; ++r) dp_[r] += jac[r * n + k] * dtheta_[k];
        locked_[k] = 0;
        ++freed;
      }
      locked -= freed;
    }
    // lock the free DOF this step would take past a limit, at the limit
    const int now =
        lock_crossing(skeleton_, q, jac, m, dp_.data(), dtheta_.data(), locked_.data(), free_);
    locked += now;
    if (now == 0 && freed == 0) break;
    if (now == 0) {  // lock_crossing lists the free DOF only when it locks
      free_.clear();
      for (int k = 0; k < n; ++k)
        if (!locked_[k]) free_.push_back(k);
    }
    if (free_.empty()) break;
    // re-solve over the free DOF for what remains of dp
    if (!solve_free(free_, damping)) {
      solved = false;
      break;
    }
  }
  return locked;
}

void DlsSolver::reject_step(bool held_worse) {
  damping_scale_ = std::min(damping_scale_ * damping_growth_, kMaxDampingScale);
  if (held_worse) held_scale_ = std::min(held_scale_ * damping_growth_, kMaxDampingScale);
  damping_growth_ = std::min(damping_growth_ * 2.0, kMaxDampingScale);
}

SolveResult DlsSolver::solve_once(Pose& pose, int max_iterations, bool give_up,
                                  const Clock::time_point* deadline) {
  SolveResult result;
  damping_scale_ = held_scale_ = 1.0;
  damping_growth_ = kInitialDampingGrowth;
  result.residual = residual(pose);
  int still = 0;
  const bool two_levels = constraints_.any_held();
  const auto held_error = [&] {
    if (!two_levels) return 0.0;
    errors(pose, false);
    return level_errors(constraints_, error_.data()).held;
  };
  double window_start = result.residual;  // the residual at the start of the stall window
  while (result.residual > settings_.tolerance && result.iterations < max_iterations) {
    result.residual = step(pose);
    ++result.iterations;
    if (settled(last_joint_step_, still)) break;
    // stalled (too little progress to be worth another seed's steps, and the held level met: it
    // takes the pulled level's drift back once that settles), or out of time
    if (give_up && result.iterations % kStallWindow == 0) {
      const double held = held_error();
      const bool held_settled = held <= kHeldMet;
      if (held_settled && result.residual > (1.0 - kStallImprovement) * window_start) break;
      window_start = result.residual;
    }
    if (deadline && result.iterations % kClockEvery == 0 && Clock::now() >= *deadline) break;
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
  // constraints that cannot be solved: refused, the pose untouched
  if (!constraint_problem(skeleton_, constraints_).empty()) {
    SolveResult refused;
    refused.residual = INFINITY;
    return refused;
  }
  const bool timed = settings_.budget_ms > 0.0;
  const bool restarts = settings_.restarts && (timed || settings_.max_restarts > 0);
  // for the solve only: damping may fall below delta; the guard's state is restored on return,
  // so the next step() runs at the damping it had before
  struct Restore {
    double &floor, &scale, &held, &growth;
    double scale_before, held_before, growth_before;
    ~Restore() {
      floor = 1.0;
      scale = scale_before;
      held = held_before;
      growth = growth_before;
    }
  } restore{min_damping_scale_, damping_scale_, held_scale_,    damping_growth_,
            damping_scale_,     held_scale_,    damping_growth_};
  min_damping_scale_ = kSolveMinDampingScale;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double, std::milli>(settings_.budget_ms));
  const Clock::time_point* clock = timed ? &deadline : nullptr;
  SolveResult best = solve_once(pose, settings_.max_iterations, restarts, clock);
  if (best.converged || !restarts) return best;

  // stalled: random restarts (a count, or within the time budget), keeping the best pose;
  // max_iterations caps the steps of all attempts together
  // attempts compare held level first: one that meets its held constraints beats one that does
  // not, whatever the pulled residual (a restart must not trade a held point for a pulled one)
  const auto held_error = [&] {
    errors(pose, false);
    return level_errors(constraints_, error_.data()).held;
  };
  const auto better = [&](const SolveResult& r, double held, double best_held) {
    const bool met = held <= kHeldMet, best_met = best_held <= kHeldMet;
    if (met != best_met) return met;
    return met ? r.residual < best.residual : held < best_held;
  };
  double best_held = held_error();
  std::vector<double> best_q = pose.q;
  int iterations = best.iterations, attempts = 1;
  const auto more = [&] {
    if (iterations >= settings_.max_iterations) return false;
    return timed ? Clock::now() < deadline : attempts <= settings_.max_restarts;
  };
  while (more()) {
    randomize(pose.q);
    forward_kinematics(skeleton_, pose);
    const SolveResult r = solve_once(pose, settings_.max_iterations - iterations, true, clock);
    iterations += r.iterations;
    ++attempts;
    if (const double held = held_error(); better(r, held, best_held)) {
      best = r;
      best_held = held;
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
