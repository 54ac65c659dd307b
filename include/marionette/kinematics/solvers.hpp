// IK solvers behind one interface, built by name: the damped least-squares solver of dls.hpp (a
// Solver itself) and the other methods it is compared with (marionette compare, marionette solve
// --solver).
//
//   name       method                                  pins  orient  COM  weights  limits
//   dls        damped least squares, ours (dls.hpp)    yes   yes     yes  yes      yes
//   transpose  Jacobian transpose, Buss's greedy       yes   yes     yes  yes      yes
//              alpha [Bus04]
//   pinv       pseudoinverse, singular values below a  yes   yes     yes  yes      yes
//              threshold dropped [Bus04]
//   sdls       selectively damped least squares [BK05] yes   yes     yes  yes(1)   yes
//   ccd        cyclic coordinate descent [WC91, Wel93] yes   no      no   yes(2)   yes(3)
//   fabrik     forward and backward reaching [AL11],   one   no      no   no       yes(3)
//              serial chains only (4)
//
// Held constraints (constraints.hpp) have priority over pulled ones in dls only; the other methods
// solve every constraint as pulled.
//
// (1) in scaled coordinates: the per-singular-vector clamps bound W^(1/2) dtheta, not dtheta.
// (2) as stiffness: a DOF of weight w takes min_w / w of its own optimal update.
// (3) by clamping each joint's update, not by the method's own constraint handling.
// (4) make_solver refuses other skeletons; see fabrik.cpp for exactly which.
// Held DOF (Constraints::held) stay still in every method but fabrik, which refuses them
// (unsupported()).
// "weights" are the per-DOF joint weights; the per-constraint weights of constraints.hpp scale
// each constraint's rows in the Jacobian methods and its squared distance in ccd (fabrik has one
// pin, so they do not matter there).
//
// The Jacobian methods (transpose, pinv, sdls) share one step: errors e = target - current per
// constraint, each clamped to max_target_step (Buss and Kim's target clamping); the Jacobian J;
// with W = diag(w) the change of variables phi = W^(1/2) dtheta, J' = J W^(-1/2), so the method's
// minimum-norm answer is the minimum-|W^(1/2) dtheta| one; DOFs that would cross a limit are
// clamped to it and locked, and the rest re-solved for what remains (the same loop as dls's,
// src/kinematics/limit_locking.hpp); then the per-DOF cap max_joint_step. Unlike dls they have
// no guard against steps that raise the error: they are the published methods, so their jitter
// can be measured.
//
// Every solver leaves q finite: a step that would produce a non-finite value is not applied.
//
// [Bus04] S. R. Buss, Introduction to inverse kinematics with Jacobian transpose, pseudoinverse and
//         damped least squares methods, 2004.
// [BK05]  S. R. Buss and J.-S. Kim, Selectively damped least squares for inverse kinematics,
//         Journal of Graphics Tools 10(3), 2005.
// [WC91]  L.-C. T. Wang and C. C. Chen, A combined optimization method for solving the inverse
//         kinematics problem of mechanical manipulators, IEEE Trans. Robotics and Automation, 1991.
// [Wel93] C. Welman, Inverse kinematics and geometric constraints for articulated figure
//         manipulation, MSc thesis, Simon Fraser University, 1993.
// [AL11]  A. Aristidou and J. Lasenby, FABRIK: a fast, iterative solver for the inverse kinematics
//         problem, Graphical Models 73(5), 2011.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "marionette/kinematics/constraints.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette {

// The per-step cap on how far a constraint is asked to move when max_target_step is 0, as a
// fraction of Skeleton::characteristic_length().
constexpr double kAutoTargetStepFraction = 0.1;

// dls: random restarts of a stalled solve() by default (a count, so that the same solve gives the
// same answer on any machine, however loaded).
constexpr int kDefaultMaxRestarts = 8;

// The settings of every solver; a field a method does not use is ignored by it.
struct SolverSettings {
  double damping = 1e-3;         // dls: delta, length^2
  double max_target_step = 0.0;  // metres per constraint per step; 0 = kAutoTargetStepFraction *
                                 // characteristic length
  double max_joint_step = 0.0;   // radians (metres) per DOF per step; 0 = the method's default:
                                 // dls 0.25, transpose 30deg, pinv 5deg (Buss's demo), sdls
                                 // gamma_max = 45deg, ccd 0.2 per joint per sweep, fabrik none
  double singular_threshold = 0.01;  // pinv: singular values below this fraction of the largest
                                     // are treated as zero (Buss's demo uses 0.01)
  int max_iterations = 1000;         // solve(): steps (dls: over all attempts)
  double tolerance = 1e-9;           // metres: solve() stops when every constraint is this close
  bool respect_limits = true;
  bool adaptive_damping = true;  // dls: its error-decrease guard (dls.hpp); off = Buss's DLS
  double rest_pull = 0.0;        // dls: g, fraction of (q_rest - q) pulled per step; 0 = off
  bool restarts = true;          // dls: solve()'s random restarts when stalled (dls.hpp)
  int max_restarts = kDefaultMaxRestarts;  // dls: restarts at most (when budget_ms is 0)
  double budget_ms = 0.0;  // dls: > 0: restart until this much wall-clock time is spent instead
                           // (milliseconds; the answer then depends on the machine's speed)
};

struct SolveResult {
  bool converged = false;
  int iterations = 0;     // steps, over all attempts
  double residual = 0.0;  // largest constraint error, metres
  int attempts = 1;       // 1 + the number of random restarts (dls)
};

class Solver {
 public:
  // The solver keeps a reference to the skeleton, which must outlive it.
  explicit Solver(const Skeleton& skeleton);
  virtual ~Solver() = default;
  Solver(const Solver&) = delete;
  Solver& operator=(const Solver&) = delete;

  // "dls", "transpose", ...: the name make_solver takes.
  virtual const char* name() const = 0;

  SolverSettings& settings() { return settings_; }
  const SolverSettings& settings() const { return settings_; }
  Constraints& constraints() { return constraints_; }
  const Constraints& constraints() const { return constraints_; }
  // Per-DOF weights w_k (> 0), initially the skeleton's.
  const std::vector<double>& weights() const { return weights_; }
  // Sets the per-DOF weights (dof_count() of them, each > 0); allocates nothing once sized.
  void set_weights(std::span<const double> weights);

  // Why the current constraints are beyond this method ("ccd: cannot hold the centre of mass"),
  // or "" if they are not. step() leaves the pose alone while this is non-empty.
  virtual std::string unsupported() const { return {}; }

  // One incremental update toward the targets. Expects forward kinematics current for pose.q and
  // leaves it current. Returns the largest constraint error after the step (metres).
  virtual double step(Pose& pose) = 0;

  // Steps until the residual is within tolerance (converged), the iteration cap is reached, or
  // the joints stop moving (settled: converged = false). Same expectations as step().
  virtual SolveResult solve(Pose& pose);

  // The largest constraint error for the pose as it is (forward kinematics current).
  double residual(const Pose& pose);

  // Largest |change| of a DOF made by the last step (0 if it changed nothing).
  double last_joint_step() const { return last_joint_step_; }

 protected:
  // Called after set_weights, for a method that keeps something derived from the weights.
  virtual void weights_changed() {}
  // The per-DOF cap (radians or metres) when settings().max_joint_step is 0; 0 = no cap.
  virtual double default_max_joint_step() const = 0;
  // The per-DOF cap of one step: settings().max_joint_step, or the method's default.
  double joint_step_cap() const {
    return settings_.max_joint_step > 0.0 ? settings_.max_joint_step : default_max_joint_step();
  }
  // The per-constraint cap of one step, metres: settings().max_target_step, or
  // kAutoTargetStepFraction of the character's size.
  double target_step_cap() const {
    return settings_.max_target_step > 0.0
               ? settings_.max_target_step
               : kAutoTargetStepFraction * skeleton_.characteristic_length();
  }
  // The solve loops' "settled" rule: kSettledSteps consecutive steps that each move no DOF by
  // more than kSettledJointStep. Counts a step that moved a DOF by at most joint_step in `still`
  // (reset by one that moved more); true once settled.
  static bool settled(double joint_step, int& still) {
    still = joint_step <= kSettledJointStep ? still + 1 : 0;
    return still >= kSettledSteps;
  }

  const Skeleton& skeleton_;
  SolverSettings settings_;
  Constraints constraints_;
  std::vector<double> weights_;
  double last_joint_step_ = 0.0;
  std::vector<double> residual_errors_;

 private:
  static constexpr int kSettledSteps = 10;
  static constexpr double kSettledJointStep = 1e-12;  // radians (metres for a slide)
};

// Every name make_solver accepts, in the order the comparison reports them.
std::span<const std::string_view> solver_names();

// Builds the solver called `name` for `skeleton` ("dls" gives a DlsSolver, dls.hpp), with
// settings whose results do not depend on the machine's speed (dls: restarts off). Errors: an
// unknown name (the message lists the known ones), or a method that does not apply to this
// skeleton (fabrik on a tree).
Result<std::unique_ptr<Solver>> make_solver(std::string_view name, const Skeleton& skeleton);

}  // namespace marionette
