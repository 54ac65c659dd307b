// The Solver interface's shared parts: solve() as a loop of step(), the residual, the weights,
// and make_solver.
#include <array>
#include <cmath>

#include "marionette/kinematics/dls.hpp"
#include "solver_internal.hpp"

namespace marionette {
namespace {

constexpr std::array<std::string_view, 6> kSolverNames = {"dls",  "transpose", "pinv",
                                                          "sdls", "ccd",       "fabrik"};

}  // namespace

Solver::Solver(const Skeleton& skeleton)
    : skeleton_(skeleton), weights_(skeleton.weights().begin(), skeleton.weights().end()) {}

void Solver::set_weights(std::span<const double> weights) {
  weights_.assign(weights.begin(), weights.end());
  weights_changed();
}

double Solver::residual(const Pose& pose) {
  residual_errors_.resize(static_cast<std::size_t>(constraints_.rows()));
  return constraint_errors(skeleton_, pose, constraints_, residual_errors_.data());
}

SolveResult Solver::solve(Pose& pose) {
  SolveResult result;
  if (!constraint_problem(skeleton_, constraints_).empty()) {
    result.residual = INFINITY;  // refused: the pose is left alone
    return result;
  }
  result.residual = residual(pose);
  if (!unsupported().empty()) return result;
  int still = 0;
  while (result.residual > settings_.tolerance && result.iterations < settings_.max_iterations) {
    result.residual = step(pose);
    ++result.iterations;
    if (settled(last_joint_step_, still)) break;
  }
  result.converged = result.residual <= settings_.tolerance;
  return result;
}

std::span<const std::string_view> solver_names() {
  return kSolverNames;
}

Result<std::unique_ptr<Solver>> make_solver(std::string_view name, const Skeleton& skeleton) {
  if (name == "dls") {
    auto dls = std::make_unique<DlsSolver>(skeleton);
    dls->settings().restarts = false;  // so that results do not depend on timing
    return std::unique_ptr<Solver>(std::move(dls));
  }
  if (name == "transpose") return solvers::make_transpose(skeleton);
  if (name == "pinv") return solvers::make_pinv(skeleton);
  if (name == "sdls") return solvers::make_sdls(skeleton);
  if (name == "ccd") return solvers::make_ccd(skeleton);
  if (name == "fabrik") return solvers::make_fabrik(skeleton);
  std::string known;
  for (std::string_view n : kSolverNames) known += (known.empty() ? "" : ", ") + std::string(n);
  return make_error("unknown solver '" + std::string(name) + "' (solvers: " + known + ")");
}

}  // namespace marionette
