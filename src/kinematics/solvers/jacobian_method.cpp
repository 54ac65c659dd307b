// The step shared by the Jacobian methods (transpose, pinv, sdls), for M constraint rows, N DOF
// (pins, orientation pins and the COM alike: constraints.hpp puts them all in metres):
//   e_c   = weight_c ClampMag(target_c - current_c, max_target_step)   per constraint c [BK05],
//           with J's rows of constraint c scaled by weight_c too (weighted least squares)
//   J'    = J W^(-1/2) over the free DOF (W = diag(w), heavier moves less)
//   phi   = direction(J', e)                                       the method itself
//   dtheta = W^(-1/2) phi;  DOFs that would cross a limit are clamped there and locked, e loses
//            their contribution (e -= J_k dtheta_k), and the others are solved again
//            (limit_locking.hpp, the loop dls uses too)
//   dtheta *= min(1, max_joint_step / max_k |dtheta_k|)
// No error-decrease guard (dls has one): these are the published methods, jitter and all. A step
// with a non-finite number in it is not applied.
#include <algorithm>
#include <cmath>

#include "../limit_locking.hpp"
#include "solver_internal.hpp"

namespace marionette::solvers {

double JacobianMethod::step(Pose& pose) {
  const int n = skeleton_.dof_count();
  const int m = constraints_.rows();
  const std::size_t un = static_cast<std::size_t>(n);
  const std::size_t um = static_cast<std::size_t>(m);
  last_joint_step_ = 0.0;
  if (!unsupported().empty()) return residual(pose);

  // workspace (allocates only when the sizes grow)
  error_.resize(um);
  dp_.resize(um);
  jacobian_.resize(um * un);
  scaled_.resize(um * un);
  phi_.resize(un);
  dtheta_.assign(un, 0.0);
  q_before_.resize(un);
  inv_sqrt_w_.resize(un);
  locked_.resize(un);
  free_.reserve(un);
  blocks_.clear();
  blocks_.reserve(constraints_.pins.size() + constraints_.orientations.size() + 2);
  const int three_row =
      static_cast<int>(constraints_.pins.size() + constraints_.orientations.size());
  for (int r = 0; r < 3 * three_row; r += 3) blocks_.push_back(r);
  if (constraints_.com.enabled) blocks_.push_back(m - 2);
  blocks_.push_back(m);
  if (m == 0) return 0.0;
  // refused input leaves the pose; with no DOF the residual is what it is
  if (!constraint_problem(skeleton_, constraints_).empty()) return INFINITY;
  if (n == 0) return residual(pose);

  // errors, each constraint's clamped to the per-step cap
  const double before = constraint_errors(skeleton_, pose, constraints_, error_.data());
  const double cap = target_step_cap();
  for (std::size_t c = 0; c + 1 < blocks_.size(); ++c) {
    double norm2 = 0.0;
    for (int r = blocks_[c]; r < blocks_[c + 1]; ++r) norm2 += error_[r] * error_[r];
    const double norm = std::sqrt(norm2);
    const double scale = norm > cap ? cap / norm : 1.0;
    for (int r = blocks_[c]; r < blocks_[c + 1]; ++r) dp_[r] = error_[r] * scale;
  }
  constraint_jacobian(skeleton_, pose, constraints_, com_scratch_, jacobian_.data());
  for (int k = 0; k < n; ++k) inv_sqrt_w_[k] = 1.0 / std::sqrt(weights_[k]);
  // constraint weights scale their rows of e and J (weighted least squares)
  row_weights_.resize(um);
  if (constraint_row_weights(constraints_, row_weights_.data()))
    for (int r = 0; r < m; ++r) {
      dp_[r] *= row_weights_[r];
      for (int k = 0; k < n; ++k)
        jacobian_[static_cast<std::size_t>(r) * un + k] *= row_weights_[r];
    }

  // the method over every DOF; lock DOFs that would cross a limit and solve again for the others
  const double* q = pose.q.data();
  const auto solve_free = [&](std::span<const int> free) {
    const int nf = static_cast<int>(free.size());
    for (int r = 0; r < m; ++r)
      for (int i = 0; i < nf; ++i)
        scaled_[static_cast<std::size_t>(r) * nf + i] =
            jacobian_[static_cast<std::size_t>(r) * un + free[i]] * inv_sqrt_w_[free[i]];
    if (!direction(scaled_.data(), m, nf, dp_.data(), phi_.data())) {
      for (int k : free) dtheta_[k] = 0.0;  // no step for these
      return false;
    }
    for (int i = 0; i < nf; ++i) dtheta_[free[i]] = phi_[i] * inv_sqrt_w_[free[i]];
    return true;
  };
  free_.clear();
  for (int k = 0; k < n; ++k) free_.push_back(k);
  if (solve_free(free_) && settings_.respect_limits)
    lock_at_limits(skeleton_, q, jacobian_.data(), m, dp_.data(), dtheta_.data(), locked_, free_,
                   solve_free);

  // the per-DOF cap; nothing non-finite gets through
  const double max_step = joint_step_cap();
  double biggest = 0.0;
  bool finite = true;
  for (int k = 0; k < n; ++k) {
    finite = finite && std::isfinite(dtheta_[k]);
    biggest = std::max(biggest, std::abs(dtheta_[k]));
  }
  if (!finite) return before;
  const double scale = max_step > 0.0 && biggest > max_step ? max_step / biggest : 1.0;

  // apply and redo forward kinematics
  std::copy(pose.q.begin(), pose.q.end(), q_before_.begin());
  for (int k = 0; k < n; ++k) pose.q[k] += dtheta_[k] * scale;
  if (settings_.respect_limits) clamp_to_limits(skeleton_, pose.q);
  recentre_rotations(skeleton_, pose.q);
  forward_kinematics(skeleton_, pose);
  for (int k = 0; k < n; ++k)
    last_joint_step_ = std::max(last_joint_step_, std::abs(pose.q[k] - q_before_[k]));
  return constraint_errors(skeleton_, pose, constraints_, error_.data());
}

}  // namespace marionette::solvers
