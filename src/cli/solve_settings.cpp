#include "solve_settings.hpp"

#include <string>

#include "marionette/commandline/cli_values.hpp"
#include "marionette/formats/text.hpp"

namespace marionette::cli {
namespace {

// Upper bounds of the restart options.
constexpr int kMaxRestartsOption = 10000;
constexpr double kMaxBudgetMs = 60000.0;  // one minute

// A positive number option, or an error naming it.
Result<double> positive_option(const ParsedArgs& args, const char* name, double fallback) {
  const auto text = args.get(name);
  if (!text) return fallback;
  const std::string option = std::string("--") + name;
  Result<double> v = parse_number_arg(*text, option, "a positive number");
  if (v && !(*v > 0.0))
    return make_error(option + ": expected a positive number, got " + marionette::quoted(*text));
  return v;
}

}  // namespace

Result<void> read_solve_settings(const ParsedArgs& args, SolverSettings& settings) {
  Result<double> damping = positive_option(args, "damping", settings.damping);
  if (!damping) return make_error(damping.error());
  settings.damping = *damping;
  Result<double> tol = positive_option(args, "tol", settings.tolerance);
  if (!tol) return make_error(tol.error());
  settings.tolerance = *tol;
  if (const auto g = args.get("rest-pull")) {
    const auto v = parse_number(*g);
    if (!v || *v < 0.0 || *v > 1.0)
      return make_error("--rest-pull: expected a number in [0, 1], got " + marionette::quoted(*g));
    settings.rest_pull = *v;
  }
  // restarts: a count by default (the same answer on any machine), wall clock only when asked
  if (const auto c = args.get("restarts")) {
    const auto v = parse_count(*c);
    if (!v || *v > kMaxRestartsOption)
      return make_error("--restarts: expected a whole number from 0 to " +
                        std::to_string(kMaxRestartsOption) + ", got " + marionette::quoted(*c));
    settings.max_restarts = *v;
  }
  if (const auto b = args.get("budget-ms")) {
    Result<double> v = parse_number_arg(*b, "--budget-ms", "milliseconds from 0 to 60000");
    if (v && (*v < 0.0 || *v > kMaxBudgetMs))
      v = make_error("--budget-ms: expected milliseconds from 0 to 60000, got " +
                     marionette::quoted(*b));
    if (!v) return make_error(v.error());
    settings.budget_ms = *v;
  }
  settings.restarts = settings.budget_ms > 0.0 || settings.max_restarts > 0;
  if (const auto it = args.get("iterations")) {
    const auto v = parse_count(*it);
    if (!v || *v == 0 || *v > kMaxSolveIterations)
      return make_error("--iterations: expected a whole number from 1 to " +
                        std::to_string(kMaxSolveIterations) + ", got " + marionette::quoted(*it));
    settings.max_iterations = *v;
  }
  return {};
}

}  // namespace marionette::cli
