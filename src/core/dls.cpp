// Damped least-squares IK step and solve; the math and the safeguards are described in dls.hpp.
#include "marionette/dls.hpp"

#include <algorithm>
#include <cmath>

namespace marionette {
namespace {

// Fraction of the character's size one step may ask a constraint to move (max_target_step = 0).
constexpr double kAutoTargetStepFraction = 0.1;
// Guard (Levenberg-Marquardt with Nielsen's damping update): after an accepted step with gain
// ratio rho = actual / predicted error reduction, the extra damping is multiplied by
// max(1/3, 1 - (2 rho - 1)^3); after an undone step by nu, and nu doubles. It stays within
// [1, kMaxDampingScale] times the user's delta.
constexpr double kMinDampingShrink = 1.0 / 3.0;
constexpr double kInitialDampingGrowth = 2.0;
constexpr double kMaxDampingScale = 1e12;
// solve(): this many consecutive steps that move no DOF by more than kSettledJointStep (radians,
// or metres) mean it has settled.
constexpr int kSettledSteps = 10;
constexpr double kSettledJointStep = 1e-12;

}  // namespace

DlsSolver::DlsSolver(const Skeleton& skeleton)
    : skeleton_(skeleton), weights_(skeleton.weights().begin(), skeleton.weights().end()) {}

double DlsSolver::squared_error(int rows) const {
  double s = 0.0;
  for (int i = 0; i < rows; ++i) s += error_[i] * error_[i];
  return s;
}

double DlsSolver::residual(const Pose& pose) {
  error_.resize(static_cast<std::size_t>(constraints_.rows()));
  constraint_errors(skeleton_, pose, constraints_, error_.data());
  return max_constraint_error(constraints_, error_.data());
}

bool DlsSolver::solve_free(int m, double damping) {
  const int n = skeleton_.dof_count();
  const int nf = static_cast<int>(free_.size());
  const double* jac = jacobian_.data();
  double* a = system_.data();
  double* x = rhs_.data();

  if (m <= nf) {
    // under-determined: (J W^-1 J^T + d I) y = dp, dtheta = W^-1 J^T y
    for (int r = 0; r < m; ++r)
      for (int c = r; c < m; ++c) {
        const double* jr = jac + r * n;
        const double* jc = jac + c * n;
        double s = 0.0;
        for (int k : free_) s += jr[k] * jc[k] / weights_[k];
        a[r * m + c] = s;
        a[c * m + r] = s;
      }
    for (int r = 0; r < m; ++r) a[r * m + r] += damping, x[r] = dp_[r];
    if (!lu_factor(a, m, pivots_.data())) return false;
    lu_solve(a, m, pivots_.data(), x);
    for (int k : free_) {
      double s = 0.0;
      for (int r = 0; r < m; ++r) s += jac[r * n + k] * x[r];
      dtheta_[k] = s / weights_[k];
    }
  } else {
    // over-determined: (J^T J + d W) dtheta = J^T dp
    for (int i = 0; i < nf; ++i) {
      const int ki = free_[i];
      for (int j = i; j < nf; ++j) {
        const int kj = free_[j];
        double s = 0.0;
        for (int r = 0; r < m; ++r) s += jac[r * n + ki] * jac[r * n + kj];
        a[i * nf + j] = s;
        a[j * nf + i] = s;
      }
      a[i * nf + i] += damping * weights_[ki];
      double b = 0.0;
      for (int r = 0; r < m; ++r) b += jac[r * n + ki] * dp_[r];
      x[i] = b;
    }
    if (!lu_factor(a, nf, pivots_.data())) return false;
    lu_solve(a, nf, pivots_.data(), x);
    for (int i = 0; i < nf; ++i) dtheta_[free_[i]] = x[i];
  }
  for (int k : free_)
    if (!std::isfinite(dtheta_[k])) return false;
  return true;
}

double DlsSolver::step(Pose& pose) {
  const int n = skeleton_.dof_count();
  const int m = constraints_.rows();
  const std::size_t un = static_cast<std::size_t>(n);
  const std::size_t um = static_cast<std::size_t>(m);
  const std::size_t big = static_cast<std::size_t>(std::max(m, n));

  // workspace (allocates only when the sizes grow)
  error_.resize(um);
  dp_.resize(um);
  jacobian_.resize(um * un);
  system_.resize(big * big);
  rhs_.resize(big);
  pivots_.resize(big);
  dtheta_.assign(un, 0.0);
  q_before_.resize(un);
  locked_.assign(un, 0);
  free_.reserve(un);
  last_step_ = StepInfo{};
  last_step_.rows = m;
  if (m == 0 || n == 0) return 0.0;

  // errors, and dp scaled so that no constraint asks for more than the per-step cap
  constraint_errors(skeleton_, pose, constraints_, error_.data());
  const double error2 = squared_error(m);
  const double worst = max_constraint_error(constraints_, error_.data());
  const double cap = settings_.max_target_step > 0.0
                         ? settings_.max_target_step
                         : kAutoTargetStepFraction * skeleton_.characteristic_length();
  const double dp_scale = worst > cap ? cap / worst : 1.0;
  for (int i = 0; i < m; ++i) dp_[i] = error_[i] * dp_scale;
  constraint_jacobian(skeleton_, pose, constraints_, com_scratch_, jacobian_.data());

  // solve over the free DOF; lock DOFs that would cross a limit and re-solve for the rest of dp
  const double damping = settings_.damping * damping_scale_;
  const double* q = pose.q.data();
  bool solved = true;
  for (;;) {
    free_.clear();
    for (int k = 0; k < n; ++k)
      if (!locked_[k]) free_.push_back(k);
    if (free_.empty()) break;
    last_step_.free_dof = static_cast<int>(free_.size());
    last_step_.under_determined = m <= last_step_.free_dof;
    if (!solve_free(m, damping)) {
      solved = false;
      break;
    }
    if (!settings_.respect_limits) break;
    bool locked_any = false;
    for (int k : free_) {
      const double wanted = q[k] + dtheta_[k];
      const double allowed = std::clamp(wanted, skeleton_.lower(k), skeleton_.upper(k));
      if (allowed == wanted) continue;
      locked_[k] = 1;
      locked_any = true;
      ++last_step_.locked;
      dtheta_[k] = allowed - q[k];
      for (int r = 0; r < m; ++r)
        dp_[r] -= jacobian_[static_cast<std::size_t>(r) * un + k] * dtheta_[k];
    }
    if (!locked_any) break;
  }
  if (!solved) {
    // singular even with damping: stay put and damp harder next time
    reject_step();
    return worst;
  }

  // cap the joint step; predict the error reduction of the linearised model for the gain ratio
  double biggest = 0.0;
  for (int k = 0; k < n; ++k) biggest = std::max(biggest, std::abs(dtheta_[k]));
  const double dtheta_scale =
      biggest > settings_.max_joint_step ? settings_.max_joint_step / biggest : 1.0;
  for (int k = 0; k < n; ++k) dtheta_[k] *= dtheta_scale;
  double predicted = 0.0;  // |e|^2 - |e - J dtheta|^2
  for (int r = 0; r < m; ++r) {
    const double* jr = jacobian_.data() + static_cast<std::size_t>(r) * un;
    double jd = 0.0;
    for (int k = 0; k < n; ++k) jd += jr[k] * dtheta_[k];
    predicted += jd * (2.0 * error_[r] - jd);
  }

  // apply the step and redo forward kinematics
  std::copy(pose.q.begin(), pose.q.end(), q_before_.begin());
  for (int k = 0; k < n; ++k) pose.q[k] += dtheta_[k];
  if (settings_.respect_limits) clamp_to_limits(skeleton_, pose.q);
  recentre_rotations(skeleton_, pose.q);
  forward_kinematics(skeleton_, pose);
  constraint_errors(skeleton_, pose, constraints_, error_.data());
  const double actual = error2 - squared_error(m);

  // guard: never accept a step that does not reduce the error
  if (settings_.adaptive_damping) {
    if (!(actual > 0.0)) {
      std::copy(q_before_.begin(), q_before_.end(), pose.q.begin());
      forward_kinematics(skeleton_, pose);
      reject_step();
      return worst;
    }
    const double rho = predicted > 0.0 ? actual / predicted : 1.0;
    const double t = 2.0 * rho - 1.0;
    damping_scale_ = std::max(1.0, damping_scale_ * std::max(kMinDampingShrink, 1.0 - t * t * t));
    damping_growth_ = kInitialDampingGrowth;
  }
  last_step_.accepted = true;
  for (int k = 0; k < n; ++k)
    last_step_.max_joint_step =
        std::max(last_step_.max_joint_step, std::abs(pose.q[k] - q_before_[k]));
  return max_constraint_error(constraints_, error_.data());
}

void DlsSolver::reject_step() {
  damping_scale_ = std::min(damping_scale_ * damping_growth_, kMaxDampingScale);
  damping_growth_ = std::min(damping_growth_ * 2.0, kMaxDampingScale);
}

SolveResult DlsSolver::solve(Pose& pose) {
  SolveResult result;
  damping_scale_ = 1.0;
  damping_growth_ = kInitialDampingGrowth;
  result.residual = residual(pose);
  int still = 0;
  while (result.residual > settings_.tolerance && result.iterations < settings_.max_iterations) {
    result.residual = step(pose);
    ++result.iterations;
    still = last_step_.max_joint_step <= kSettledJointStep ? still + 1 : 0;
    if (still >= kSettledSteps) break;
  }
  result.converged = result.residual <= settings_.tolerance;
  return result;
}

}  // namespace marionette
