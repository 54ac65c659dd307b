// marionette ik-protocol: TRAC-IK's evaluation protocol on a robot arm.
//
// Beeson and Ames (TRAC-IK, Humanoids 2015) measure a solver on an arm by sampling random joint
// configurations within the limits, taking each one's end-effector pose from forward kinematics as
// the target, and solving from a seed at the middle of the limits; a solve counts when the pose is
// met within the tolerance inside the time budget. The full pose is three position pins on the
// chain's tip link (its origin and two points kPinSpread away along its x and y axes), so position
// and orientation are both held. The chain is TRAC-IK's chain_start .. chain_end (--base, --tip;
// chain.hpp): by default from the root to the tip of the chain with the most DOF, and every DOF
// outside it is held still (at the middle of its limits, in the goals and the solves).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ostream>
#include <random>

#include <unistd.h>

#include "chain.hpp"
#include "marionette/commandline/cli_values.hpp"
#include "marionette/commandline/command.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/formats/json_writer.hpp"
#include "marionette/formats/link_frames.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/kinematics/dls.hpp"

namespace marionette::cli {
namespace {

// Distance of the two off-origin pins from the end link's origin, metres.
constexpr double kPinSpread = 0.1;
// TRAC-IK's defaults: 1e-5 m, 5 ms.
constexpr double kDefaultTolerance = 1e-5;
constexpr double kDefaultBudgetMs = 5.0;
constexpr int kDefaultSamples = 10000;
// The most --samples a user may ask for (at the 5 ms budget, under 2 hours).
constexpr int kMaxSamples = 1000000;

int bad(std::ostream& err, const std::string& message) {
  err << "marionette ik-protocol: " << message << '\n';
  return kExitBadInput;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5));
  return v[i];
}

int run(const ParsedArgs& args, std::ostream& out, std::ostream& err) {
  Result<Model> model = load_model_arg(*args.get("model"));
  if (!model) return bad(err, model.error());
  print_notes(*model, err, "ik-protocol");
  const Skeleton& s = model->skeleton;

  int samples = kDefaultSamples;
  if (const auto v = args.get("samples")) {
    const auto n = parse_count(*v);
    if (!n || *n == 0 || *n > kMaxSamples)
      return bad(err, "--samples: expected a whole number from 1 to " +
                          std::to_string(kMaxSamples) + ", got " + marionette::quoted(*v));
    samples = *n;
  }
  double budget_ms = kDefaultBudgetMs, tolerance = kDefaultTolerance;
  if (const auto v = args.get("budget-ms")) {
    Result<double> b = parse_number_arg(*v, "--budget-ms", "a positive number");
    if (!b) return bad(err, b.error());
    if (!(*b > 0.0))
      return bad(err, "--budget-ms: expected a positive number, got " + marionette::quoted(*v));
    budget_ms = *b;
  }
  if (const auto v = args.get("tol")) {
    Result<double> t = parse_number_arg(*v, "--tol", "a positive number");
    if (!t) return bad(err, t.error());
    if (!(*t > 0.0))
      return bad(err, "--tol: expected a positive number, got " + marionette::quoted(*v));
    tolerance = *t;
  }
  unsigned seed = 1;
  if (const auto v = args.get("seed")) {
    const auto n = parse_count(*v);
    if (!n) return bad(err, "--seed: expected a whole number, got " + marionette::quoted(*v));
    seed = static_cast<unsigned>(*n);
  }

  // the chain and its end link; the seed pose: the middle of every limited range
  Result<Chain> chain = chain_from_args(s, args.get("base"), args.get("tip"), deepest_tip(s));
  if (!chain) return bad(err, chain.error());
  const int tip = chain->tip;
  std::vector<double> middle(static_cast<std::size_t>(s.dof_count()), 0.0);
  for (int k = 0; k < s.dof_count(); ++k)
    if (std::isfinite(s.lower(k)) && std::isfinite(s.upper(k)))
      middle[k] = 0.5 * (s.lower(k) + s.upper(k));
  // in the tip's link frame (a URDF link frame, link_frames.hpp), as --write-batch writes them
  const Vec3 points[3] = {{0, 0, 0}, {kPinSpread, 0, 0}, {0, kPinSpread, 0}};

  DlsSolver solver(s);
  SolverSettings& settings = solver.settings();
  settings.damping = model->damping;
  settings.tolerance = tolerance;
  settings.budget_ms = budget_ms;
  settings.restarts = true;
  settings.max_iterations = 1 << 30;  // the time budget decides
  for (const Vec3& p : points)
    solver.constraints().pins.push_back({tip, body_point_from_frame(*model, tip, p), Vec3(0.0)});
  solver.constraints().held = chain->held;

  // --write-batch: the problems as `solve --batch` lines (batch_problem.hpp), not solved here
  const std::optional<std::string> batch_out = args.get("write-batch");
  std::string batch;

  std::mt19937 rng(seed);
  Pose goal(s), pose(s);
  std::vector<double> times_us, attempts;
  times_us.reserve(static_cast<std::size_t>(samples));
  int solved = 0;
  const bool progress = !args.has("json") && !batch_out;
  const bool terminal = isatty(STDERR_FILENO) != 0;
  for (int i = 0; i < samples; ++i) {
    // a random configuration within the limits (continuous joints in [-pi, pi]); its pose is the
    // target
    for (int k = 0; k < s.dof_count(); ++k) {
      const double lo = std::isfinite(s.lower(k)) ? s.lower(k) : -kPi;
      const double hi = std::isfinite(s.upper(k)) ? s.upper(k) : kPi;
      const double drawn = std::uniform_real_distribution<double>(lo, hi)(rng);
      goal.q[k] = solver.constraints().is_held(k) ? middle[k] : drawn;  // held DOF stay
    }
    forward_kinematics(s, goal);
    for (int p = 0; p < 3; ++p)
      solver.constraints().pins[p].target =
          point_world(goal, tip, solver.constraints().pins[p].p_body);

    if (batch_out) {
      JsonWriter j;
      j.begin_object().key("pins").begin_array();
      for (std::size_t p = 0; p < solver.constraints().pins.size(); ++p) {
        const Pin& pin = solver.constraints().pins[p];
        const double point[3] = {points[p].x, points[p].y, points[p].z};
        const double target[3] = {pin.target.x, pin.target.y, pin.target.z};
        j.begin_object().key("link").value(s.link(tip).name).key("point").numbers(point);
        j.key("target").numbers(target).end_object();
      }
      j.end_array().key("q0").numbers(middle);
      if (!chain->held.empty()) {
        if (args.has("base")) j.key("base").value(s.link(chain->base).name);
        j.key("tip").value(s.link(tip).name);
      }
      Result<std::string> line = j.end_object().text();
      if (!line) {
        err << "marionette ik-protocol: " << line.error() << '\n';
        return kExitFailure;
      }
      batch += *line + '\n';
      continue;
    }
    pose.q = middle;
    forward_kinematics(s, pose);
    const auto start = std::chrono::steady_clock::now();
    const SolveResult r = solver.solve(pose);
    const auto stop = std::chrono::steady_clock::now();
    times_us.push_back(std::chrono::duration<double, std::micro>(stop - start).count());
    attempts.push_back(r.attempts);
    solved += r.converged ? 1 : 0;
    if (progress && ((i + 1) % 1000 == 0 || i + 1 == samples)) {
      // redrawn in place on a terminal, a line each otherwise (a log, a pipe)
      char line[128];
      std::snprintf(line, sizeof line, "%s%s: %d/%d samples, %.2f%% solved%s", terminal ? "\r" : "",
                    s.name().c_str(), i + 1, samples, 100.0 * solved / (i + 1),
                    terminal ? "" : "\n");
      err << line << std::flush;
    }
  }
  if (progress && terminal) err << '\n';
  if (batch_out) {
    if (Result<void> w = write_file_atomic(*batch_out, batch); !w) {
      err << "marionette ik-protocol: " << w.error() << '\n';
      return kExitFailure;
    }
    out << "wrote " << *batch_out << ": " << samples << " problems\n";
    return kExitOk;
  }

  double mean_us = 0.0, mean_attempts = 0.0;
  for (std::size_t i = 0; i < times_us.size(); ++i)
    mean_us += times_us[i], mean_attempts += attempts[i];
  mean_us /= samples;
  mean_attempts /= samples;
  const double rate = 100.0 * solved / samples;
  if (args.has("json")) {
    JsonWriter j;
    j.begin_object().key("model").value(s.name()).key("dof").value(s.dof_count());
    j.key("base").value(s.link(chain->base).name).key("tip").value(s.link(tip).name);
    j.key("chain_dof").value(chain->dof);
    j.key("samples").value(samples).key("solved").value(solved).key("success_percent").value(rate);
    j.key("mean_us").value(mean_us).key("median_us").value(percentile(times_us, 0.5));
    j.key("p95_us").value(percentile(times_us, 0.95)).key("mean_attempts").value(mean_attempts);
    j.key("tolerance_m").value(tolerance).key("budget_ms").value(budget_ms).end_object();
    Result<std::string> text = j.text();
    if (!text) {
      err << "marionette ik-protocol: " << text.error() << '\n';
      return kExitFailure;
    }
    out << *text << '\n';
  } else {
    char line[256];
    std::snprintf(line, sizeof line,
                  "%s (%d DOF from '%s' to '%s'): %d/%d solved (%.2f%%), time mean %.0f us, median "
                  "%.0f us, p95 %.0f us, %.2f attempts on average (tolerance %g m, budget %g ms)\n",
                  s.name().c_str(), chain->dof, s.link(chain->base).name.c_str(),
                  s.link(tip).name.c_str(), solved, samples, rate, mean_us,
                  percentile(times_us, 0.5), percentile(times_us, 0.95), mean_attempts, tolerance,
                  budget_ms);
    out << line;
  }
  return kExitOk;
}

}  // namespace

Command ik_protocol_command() {
  return {"ik-protocol",
          "TRAC-IK's benchmark on an arm: random reachable poses, success rate and time",
          "marionette ik-protocol --model ARM.urdf [--base LINK] [--tip LINK] [--samples N] "
          "[--budget-ms MS] [--tol T] [--seed S] [--write-batch FILE] [--json]",
          "Samples N configurations within the joint limits, takes each one's tip-link pose from\n"
          "forward kinematics as the target (three pins on the tip link: full position and\n"
          "orientation), and solves from the middle of the limits with damped least squares and\n"
          "random restarts within the time budget. Prints the share solved within the tolerance\n"
          "and the solve times (TRAC-IK, Beeson and Ames 2015: 10000 samples, 1e-5 m, 5 ms). The\n"
          "chain runs from --base down to --tip (TRAC-IK's chain_start and chain_end; default:\n"
          "from the root to the tip of the chain with the most DOF); every DOF outside it is held\n"
          "still at the middle of its limits. A tip that no DOF moves is refused.",
          {{"model", "FILE", "a robot arm (.urdf or .model)", false, true},
           {"base", "LINK", "the chain's first link, its own joint excluded (default: the root)"},
           {"tip", "LINK",
            "the chain's end link, pinned (default: the tip of the chain with the most DOF)"},
           {"samples", "N",
            "random configurations (default 10000, at most " + std::to_string(kMaxSamples) + ")"},
           {"budget-ms", "MS", "time budget per solve (default 5)"},
           {"tol", "T", "tolerance per pin in metres (default 1e-5)"},
           {"seed", "S", "random seed (default 1)"},
           {"write-batch", "FILE",
            "write the samples as 'marionette solve --batch' problems to FILE instead of "
            "solving them"},
           {"json", "", "print JSON"}},
          run};
}

}  // namespace marionette::cli
