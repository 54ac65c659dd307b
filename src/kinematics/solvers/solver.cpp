// The Solver interface's shared parts: solve() as a loop of step(), the residual, and make_solver.
#include <array>

#include "solver_internal.hpp"

namespace marionette {
namespace {

// solve(): this many consecutive steps that move no DOF by more than kSettledJointStep (radians,
// or metres) mean it has settled (the same rule as DlsSolver::solve).
constexpr int kSettledSteps = 10;
constexpr double kSettledJointStep = 1e-12;

constexpr std::array<std::string_view, 6> kSolverNames = {"dls",  "transpose", "pinv",
                                                          "sdls", "ccd",       "fabrik"};

}  // namespace

Solver::Solver(const Skeleton& skeleton)
    : skeleton_(skeleton), weights_(skeleton.weights().begin(), skeleton.weights().end()) {}

double Solver::residual(const Pose& pose) {
  residual_errors_.resize(static_cast<std::size_t>(constraints_.rows()));
  constraint_errors(skeleton_, pose, constraints_, residual_errors_.data());
  return max_constraint_error(constraints_, residual_errors_.data());
}

SolveResult Solver::solve(Pose& pose) {
  SolveResult result;
  result.residual = residual(pose);
  if (!unsupported().empty()) return result;
  int still = 0;
  while (result.residual > settings_.tolerance && result.iterations < settings_.max_iterations) {
    result.residual = step(pose);
    ++result.iterations;
    still = last_joint_step_ <= kSettledJointStep ? still + 1 : 0;
    if (still >= kSettledSteps) break;
  }
  result.converged = result.residual <= settings_.tolerance;
  return result;
}

std::span<const std::string_view> solver_names() {
  return kSolverNames;
}

Result<std::unique_ptr<Solver>> make_solver(std::string_view name, const Skeleton& skeleton) {
  if (name == "dls") return solvers::make_dls(skeleton);
  if (name == "transpose") return solvers::make_transpose(skeleton);
  if (name == "pinv") return solvers::make_pinv(skeleton);
  if (name == "sdls") return solvers::make_sdls(skeleton);
  if (name == "ccd") return solvers::make_ccd(skeleton);
  if (name == "fabrik") return solvers::make_fabrik(skeleton);
  std::string known;
  for (std::string_view n : kSolverNames) known += (known.empty() ? "" : ", ") + std::string(n);
  return make_error("unknown solver '" + std::string(name) + "' (solvers: " + known + ")");
}

namespace solvers {

double target_step_cap(const SolverSettings& settings, const Skeleton& skeleton) {
  return settings.max_target_step > 0.0
             ? settings.max_target_step
             : kAutoTargetStepFraction * skeleton.characteristic_length();
}

}  // namespace solvers
}  // namespace marionette
