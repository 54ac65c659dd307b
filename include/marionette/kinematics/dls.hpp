// Damped least-squares inverse kinematics [Wam86, Bus04], with joint weights and joint limits.
//
// Each step solves, for the M constraint rows and the N free DOF, the smaller of two equivalent
// systems (they are equal by the push-through identity (J^T J + d W) W^-1 J^T = J^T (J W^-1 J^T + d
// I)):
//   M <= N (under-determined):  dtheta = W^-1 J^T (J W^-1 J^T + d I)^-1 dp      (M x M system)
//   M >  N (over-determined):   dtheta = (J^T J + d W)^-1 J^T dp                (N x N system)
// Both minimise |J dtheta - dp|^2 + d * sum_k w_k dtheta_k^2, so a heavy joint (large w_k) moves
// less. d is the user's damping delta (units of length^2 when the rows are positions).
//
// Safeguards: dp is scaled down uniformly so no constraint asks for more than max_target_step per
// step; dtheta is scaled so no DOF moves more than max_joint_step; DOFs that would cross a limit
// are clamped to it and locked, and the rest re-solved for what remains of dp. A step that does not
// reduce the squared error is undone and the damping raised (Levenberg-Marquardt, with Nielsen's
// gain-ratio update); accepted steps bring it back toward d. So the error never grows (once it is
// above the tolerance), an unreachable target settles at the closest reachable pose, and q never
// becomes NaN.
//
// Rest pull (KDL's pinv_nso idea, damped): with rest_pull = g > 0 each under-determined step adds
//   dtheta_null = z - W^-1 J^T (J W^-1 J^T + e I)^-1 J z,   z = g (q_rest - q),
// z projected into the null space of the constraint rows (e tiny, so the projection is exact where
// J has rank and a contraction everywhere), so redundant DOF drift back toward the rest pose
// without moving the pins.
//
// Restarts (TRAC-IK's idea): when solve() stalls short of the tolerance it starts again from a
// random pose within the joint limits, until it converges or the time budget is spent, and keeps
// the best pose found.
#pragma once

#include <chrono>
#include <cstdint>
#include <span>
#include <vector>

#include "marionette/kinematics/solvers.hpp"

namespace marionette {

// What the last step() did, for tests and the window's panel.
struct StepInfo {
  int rows = 0;                   // M, constraint rows
  int free_dof = 0;               // N, DOF not locked at a limit
  bool under_determined = false;  // true: the M x M system was solved, false: the N x N one
  int locked = 0;                 // DOF clamped at a limit this step
  bool accepted = false;          // false if the step was undone (or nothing was solved)
  double max_joint_step = 0.0;    // largest |change| of a DOF (0 if not accepted)
};

// The Solver "dls". Its settings are SolverSettings (solvers.hpp); max_joint_step 0 means
// kDefaultMaxJointStep. Honours pins, orientation pins, the COM, joint weights and limits.
class DlsSolver final : public Solver {
 public:
  // The per-DOF cap of a step when settings().max_joint_step is 0, radians (metres for a slide).
  static constexpr double kDefaultMaxJointStep = 0.25;

  // The solver keeps a reference to the skeleton, which must outlive it.
  explicit DlsSolver(const Skeleton& skeleton);

  const char* name() const override { return "dls"; }

  // The pose the rest pull draws redundant DOF toward (default: q = 0 clamped into the limits).
  const std::vector<double>& rest_pose() const { return rest_; }
  void set_rest_pose(std::vector<double> q);

  // One incremental update toward the targets. Expects forward kinematics current for pose.q (as
  // after Pose's constructor, forward_kinematics or a previous step) and leaves it current.
  // Returns the largest constraint error after the step. Allocates nothing once warmed up for a
  // given number of constraints.
  double step(Pose& pose) override;

  // Steps until the residual is within tolerance (converged), the iteration cap is reached, or
  // the joints stop moving (settled: converged = false); then, with restarts on, tries random
  // seeds within the time budget. Leaves the best pose found. Same expectations as step().
  SolveResult solve(Pose& pose) override;

  // Extra damping factor of the guard (1 = the user's delta), for display.
  double damping_scale() const { return damping_scale_; }
  const StepInfo& last_step() const { return last_step_; }

 protected:
  void weights_changed() override;
  double default_max_joint_step() const override { return kDefaultMaxJointStep; }

 private:
  void size_workspace(int rows, int dof);
  // dtheta for the damped system of the m x n Jacobian `jac` (row-major), weights w and 1 / w
  // (unit: all weights 1), right-hand side dp_; false if singular or not finite.
  // With `pull` (n entries, nullable) the null-space pull of that vector is added. `gram`
  // (nullable, only for m = 3 <= n) holds J W^-1 J^T's six distinct entries if already known.
  bool solve_dense(const double* jac, int m, int n, const double* w, const double* inv_w, bool unit,
                   double damping, const double* pull, const double* gram, double* dtheta);
  // solve_dense for m = 3 <= n (one pin or one orientation pin: the window's drag), written out;
  // jw = J W^-1 (jac itself for unit weights).
  bool solve_three_rows(const double* jac, const double* jw, int n, double damping,
                        const double* pull, const double* gram, double* dtheta);
  // solve_dense over the DOF `free` only (a compacted copy of their columns), into dtheta_
  bool solve_free(std::span<const int> free, double damping);
  using Clock = std::chrono::steady_clock;
  // One run of the step loop (no restarts), at most max_iterations steps; with a deadline it also
  // stops when out of time or stalled (see dls.cpp).
  SolveResult solve_once(Pose& pose, int max_iterations, const Clock::time_point* deadline);
  // A random pose within the joint limits (unlimited angles in [-pi, pi], free translations kept).
  void randomize(std::vector<double>& q);
  double squared_error(int rows) const;
  // constraint_errors into error_ (the largest error); one_pin: the constraints are one pin
  double errors(const Pose& pose, bool one_pin);
  // the guard's answer to an undone step: damp harder next time
  void reject_step();

  std::vector<double> inv_weights_, rest_;
  bool unit_weights_ = true;
  double damping_scale_ = 1.0;
  double min_damping_scale_ = 1.0;  // the guard's floor: 1 in step(), lower inside solve()
  double damping_growth_ = 2.0;
  StepInfo last_step_;

  // workspace, sized when the number of rows or DOF changes
  int ws_rows_ = -1, ws_dof_ = -1;
  std::vector<double> error_, dp_, jd_, row_weight_, jacobian_, scaled_, system_, rhs_, dtheta_,
      q_before_;
  bool jd_valid_ = false;  // jd_ holds J dtheta (the under-determined solve gives it exactly)
  std::vector<double> compact_, compact_w_, compact_inv_w_, compact_dtheta_, compact_pull_;
  std::vector<double> gram_, null_rhs_, pull_;
  double pin_gram_[6] = {};                // one pin, unit weights: J J^T from the Jacobian pass
  std::uint32_t rng_state_ = 0x9E3779B9u;  // restarts' random seeds: deterministic per solver
  std::vector<int> pivots_, free_;
  std::vector<char> locked_;
  ComScratch com_scratch_;
};

}  // namespace marionette
