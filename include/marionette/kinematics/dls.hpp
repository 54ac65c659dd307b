// Damped least-squares inverse kinematics [Wam86, Bus04], with joint weights, joint limits and two
// priority levels.
//
// Each step solves, for the M constraint rows and the N free DOF, the smaller of two equivalent
// systems (they are equal by the push-through identity (J^T J + d W) W^-1 J^T = J^T (J W^-1 J^T + d
// I)):
//   M <= N (under-determined):  dtheta = W^-1 J^T (J W^-1 J^T + d I)^-1 dp      (M x M system)
//   M >  N (over-determined):   dtheta = (J^T J + d W)^-1 J^T dp                (N x N system)
// Both minimise |J dtheta - dp|^2 + d * sum_k w_k dtheta_k^2, so a heavy joint (large w_k) moves
// less. d is the user's damping delta (units of length^2 when the rows are positions). The
// under-determined path forms no N x N matrix: memory is O(N M).
//
// Priority (constraints.hpp: held and pulled constraints): with held rows J1 and pulled rows J2,
// the held level is solved first, dtheta1 = W^-1 J1^T (J1 W^-1 J1^T + d I)^-1 dp1, and the pulled
// level in the null space of the held one (strict task priority, Siciliano and Slotine 1991,
// Baerlocher and Boulic 2004), each with its own damping:
//   dtheta2 = W^-1 B^T (B W^-1 B^T + d I)^-1 (dp2 - J2 dtheta1),  B = J2 P1,
//   P1 = I - W^-1 J1^T (J1 W^-1 J1^T)^-1 J1,
// so a pulled target out of reach never moves a held point (to first order; the held level takes
// the second-order drift back every step). Held constraints that conflict share their error by
// least squares. src/kinematics/dls_system.hpp has the M x M form of this that the step solves.
//
// Safeguards: dp is scaled down, per level, so no constraint asks for more than max_target_step
// per step; dtheta is scaled so no DOF moves more than max_joint_step; DOFs that would cross a
// limit are clamped to it and locked, and the rest re-solved for what remains of dp. A step that
// does not reduce the error is undone and the damping raised (Levenberg-Marquardt, with Nielsen's
// gain-ratio update); accepted steps bring it back toward d. With held constraints the test is
// lexicographic, held first: a step is kept if the held error |e_h|^2 grows by no more than
// kHeldSlack^2 and either the pulled error |e_p|^2 falls or the held error falls (a correction of
// the held level's drift); each level has its own damping factor. So the error never grows (once
// it is above the tolerance), an unreachable target settles at the closest reachable pose, and q
// never becomes NaN. Constraints that cannot be solved (a
// non-finite target, a link out of range: constraint_problem) are refused: the pose stays and the
// residual is +infinity.
//
// Rest pull (KDL's pinv_nso idea, damped): with rest_pull = g > 0 each under-determined step adds
//   dtheta_null = z - W^-1 J^T (J W^-1 J^T + e I)^-1 J z,   z = g (q_rest - q),
// z projected into the null space of every constraint row (e tiny, so the projection is exact where
// J has rank and a contraction everywhere), so redundant DOF drift back toward the rest pose
// without moving the pins.
//
// Restarts (TRAC-IK's idea): when solve() stalls short of the tolerance it starts again from a
// random pose within the joint limits, at most max_restarts times (seeded per solver, so the same
// solve gives the same answer on any machine), or, when a wall-clock budget_ms is given, until
// that time is spent; either way within max_iterations steps in all, keeping the best pose found.
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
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
  int held_rows = 0;              // rows of held constraints (solved first)
  bool accepted = false;          // false if the step was undone (or nothing was solved)
  double max_joint_step = 0.0;    // largest |change| of a DOF (0 if not accepted)
};

class DlsSystem;
struct DlsProblem;

// The Solver "dls". Its settings are SolverSettings (solvers.hpp); max_joint_step 0 means
// kDefaultMaxJointStep. Honours pins, orientation pins, the COM, held and pulled constraints,
// joint weights and limits.
class DlsSolver final : public Solver {
 public:
  // The per-DOF cap of a step when settings().max_joint_step is 0, radians (metres for a slide).
  static constexpr double kDefaultMaxJointStep = 0.25;
  // How far a step may move the held points (Euclidean, over every held row) while it makes
  // progress on the pulled ones, metres; the next step takes the drift back.
  static constexpr double kHeldSlack = 1e-4;
  // A held error below this is not worth a step that does not also help the pulled level, metres.
  static constexpr double kHeldFloor = 1e-12;

  // The solver keeps a reference to the skeleton, which must outlive it.
  explicit DlsSolver(const Skeleton& skeleton);
  ~DlsSolver() override;

  const char* name() const override { return "dls"; }

  // The pose the rest pull draws redundant DOF toward (default: q = 0 clamped into the limits).
  const std::vector<double>& rest_pose() const { return rest_; }
  void set_rest_pose(std::vector<double> q);

  // One incremental update toward the targets. Expects forward kinematics current for pose.q (as
  // after Pose's constructor, forward_kinematics or a previous step) and leaves it current.
  // Returns the largest constraint error after the step (+infinity, the pose untouched, for
  // constraints constraint_problem refuses). Allocates nothing once warmed up for a given number
  // of constraints.
  double step(Pose& pose) override;

  // Steps until the residual is within tolerance (converged), the iteration cap is reached, or
  // the joints stop moving (settled: converged = false); then, with restarts on, tries random
  // seeds (max_restarts, or within budget_ms when that is given). Leaves the best pose found and
  // the guard's damping as it was before. Same expectations as step().
  SolveResult solve(Pose& pose) override;

  // Extra damping factor of the guard (1 = the user's delta), for display: of the pulled level
  // (or the only one), and of the held level.
  double damping_scale() const { return damping_scale_; }
  double held_damping_scale() const { return held_scale_; }
  const StepInfo& last_step() const { return last_step_; }
  // Per constraint row, from the last step's solve: for a held row, the pull the pulled
  // constraints' remaining error puts on it (which way they would move it if it were let go;
  // balance lets the COM rows go when it points inside); 0 for a pulled row. rows() values, or
  // none before a step has solved for the current constraints.
  std::span<const double> held_pull() const;

 protected:
  void weights_changed() override;
  double default_max_joint_step() const override { return kDefaultMaxJointStep; }

 private:
  void size_workspace(int rows, int dof);
  // solves the step's system over the DOF `free` only (a compacted copy of their columns), into
  // dtheta_
  bool solve_free(std::span<const int> free, double damping);
  // the rows, their wished motion and each level's damping, as both systems below take them
  void level_settings(DlsProblem& p, double damping) const;
  // the step's system over every DOF (gram: J J^T of one pin, from the Jacobian pass, or null)
  bool solve_all(double damping, const double* gram);
  // The joint limits as an active set on a step dtheta_ that crosses one: DOF locked at the limit
  // they would cross and the others re-solved for what remains of dp (limit_locking.hpp), and a
  // locked DOF freed again when the re-solved step's residual pulls it back inside (the
  // Karush-Kuhn-Tucker sign test of bound-constrained least squares). Returns the DOF left
  // locked; `solved` false if a re-solve failed.
  int limit_active_set(const Pose& pose, double damping, bool& solved);
  using Clock = std::chrono::steady_clock;
  // One run of the step loop (no restarts), at most max_iterations steps; with `give_up` it also
  // stops when stalled, and with a deadline when out of time (see dls.cpp).
  SolveResult solve_once(Pose& pose, int max_iterations, bool give_up,
                         const Clock::time_point* deadline);
  // A random pose within the joint limits (unlimited angles in [-pi, pi], free translations kept).
  void randomize(std::vector<double>& q);
  // the squared errors of error_, held rows and pulled rows
  void squared_errors(int rows, double& held, double& pulled) const;
  // constraint_errors into error_ (the largest error); one_pin: the constraints are one pin
  double errors(const Pose& pose, bool one_pin);
  // the guard's answer to an undone step: damp harder next time (the held level too when the
  // step made the held error worse)
  void reject_step(bool held_worse);

  std::vector<double> inv_weights_, rest_;
  bool unit_weights_ = true;
  double damping_scale_ = 1.0;      // the pulled level's (a single level's) extra damping
  double held_scale_ = 1.0;         // the held level's
  double min_damping_scale_ = 1.0;  // the guard's floor: 1 in step(), lower inside solve()
  double damping_growth_ = 2.0;
  StepInfo last_step_;

  // workspace, sized when the number of rows or DOF changes
  int ws_rows_ = -1, ws_dof_ = -1;
  std::vector<double> error_, dp_, jd_, row_weight_, jacobian_, dtheta_, q_before_;
  std::vector<char> held_;  // per row: 1 for a held constraint's rows
  int held_rows_ = 0;
  std::vector<double> compact_, compact_w_, compact_inv_w_, compact_dtheta_, compact_pull_,
      compact_jd_, pull_;
  std::unique_ptr<DlsSystem> system_;
  double pin_gram_[6] = {};                // one pin, unit weights: J J^T from the Jacobian pass
  std::uint32_t rng_state_ = 0x9E3779B9u;  // restarts' random seeds: deterministic per solver
  std::vector<int> free_;
  std::vector<char> locked_;
  ComScratch com_scratch_;
};

}  // namespace marionette
