// The solve settings a user gives (--damping, --tol, --rest-pull, --budget-ms, --iterations), read
// the same way by one `marionette solve` and by `solve --batch`. Private to cli.
#pragma once

#include "marionette/commandline/options.hpp"
#include "marionette/kinematics/solvers.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette::cli {

// The most --iterations a user may ask for (a solve of 1000 steps is the default).
inline constexpr int kMaxSolveIterations = 1000000;

// Overrides `settings` with the options given; an error is one line naming the option.
// --budget-ms 0 turns the random restarts off.
Result<void> read_solve_settings(const ParsedArgs& args, SolverSettings& settings);

}  // namespace marionette::cli
