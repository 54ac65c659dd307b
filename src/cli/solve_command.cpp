// marionette solve: damped least-squares IK for pins (and optionally the COM's xy) on a model.
#include <chrono>
#include <cstdio>
#include <ostream>
#include <string_view>

#include "batch_solve.hpp"
#include "chain.hpp"
#include "marionette/commandline/cli_values.hpp"
#include "marionette/commandline/command.hpp"
#include "marionette/formats/json_writer.hpp"
#include "marionette/formats/link_frames.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/kinematics/dls.hpp"
#include "marionette/kinematics/solvers.hpp"
#include "solve_settings.hpp"

namespace marionette::cli {
namespace {

// The most DOF ccd and fabrik take: their sweeps cost DOF^2 per iteration (2000 DOF: about 0.1 s
// per iteration; a 100000-joint chain would take minutes for two).
constexpr int kMaxSweepDof = 2000;

int bad(std::ostream& err, const std::string& message) {
  err << "marionette solve: " << message << '\n';
  return kExitBadInput;
}

int run(const ParsedArgs& args, std::ostream& out, std::ostream& err) {
  Result<Model> model = load_model_arg(*args.get("model"), load_options_from(args));
  if (!model) return bad(err, model.error());
  print_notes(*model, err, "solve");
  if (args.has("batch")) return run_batch(args, *model, out, err);  // batch_solve.hpp
  if (args.has("threads")) return bad(err, "--threads needs --batch");
  const Skeleton& s = model->skeleton;
  const std::size_t n = static_cast<std::size_t>(s.dof_count());

  DlsSolver solver(s);
  SolverSettings& settings = solver.settings();
  settings.damping = model->damping;
  // --hold: held (solved first: a pulled target out of reach never moves them), then --pin:
  // pulled; the JSON lists them in that order. Points in LINK's frame (link_frames.hpp).
  for (const char* option : {"hold", "pin"}) {
    for (const std::string& text : args.all(option)) {
      Result<Pin> pin = parse_pin(text, *model);
      if (!pin) return bad(err, pin.error());
      pin->held = std::string_view(option) == "hold";
      solver.constraints().pins.push_back(*pin);
    }
  }
  for (const char* option : {"orient", "hold-orient"}) {
    const std::string name = std::string("--") + option;
    for (const std::string& text : args.all(option)) {
      // LINK=rx,ry,rz: the link frame's world orientation as a rotation vector (radians)
      const std::size_t eq = text.find('=');
      const int link = eq == std::string::npos ? -1 : s.find_link(text.substr(0, eq));
      if (eq == std::string::npos)
        return bad(err, name + ": expected LINK=rx,ry,rz, got " + marionette::quoted(text));
      if (link < 0)
        return bad(err, name + ": unknown link " + marionette::quoted(text.substr(0, eq)));
      auto r = parse_exact_list(text.substr(eq + 1), 3, name.c_str(), "a rotation vector rx,ry,rz");
      if (!r) return bad(err, r.error());
      const bool held = std::string_view(option) == "hold-orient";
      // the link frame's orientation as the body's
      const Mat3 wanted = exp_so3({(*r)[0], (*r)[1], (*r)[2]});
      solver.constraints().orientations.push_back(
          {link, body_rotation_for_frame(*model, link, wanted), 0.0, 1.0, held});
    }
  }
  if (const auto com = args.get("com-xy")) {
    auto xy = parse_exact_list(*com, 2, "--com-xy", "x,y");
    if (!xy) return bad(err, xy.error());
    solver.constraints().com = {true, (*xy)[0], (*xy)[1]};
  }
  if (solver.constraints().rows() == 0)
    return bad(err, "nothing to solve: give --pin, --hold, --orient, --hold-orient or --com-xy");
  // --tip (and --base): only the chain between them moves (chain.hpp)
  if (args.has("base") && !args.has("tip"))
    return bad(err, "--base needs --tip (the chain runs from --base down to --tip)");
  if (args.has("tip")) {
    Result<Chain> chain = chain_from_args(s, args.get("base"), args.get("tip"), -1);
    if (!chain) return bad(err, chain.error());
    solver.constraints().held = chain->held;
  }

  if (Result<void> read = read_solve_settings(args, settings); !read) return bad(err, read.error());
  if (const auto w = args.get("weights")) {
    auto values = parse_exact_list(*w, n, "--weights", "one per DOF");
    if (!values) return bad(err, values.error());
    for (double v : *values)
      if (!(v > 0.0)) return bad(err, "--weights: every weight must be positive");
    solver.set_weights(std::move(values).value());
  }
  Pose pose(s);
  if (const auto q0 = args.get("q0")) {
    auto values = parse_exact_list(*q0, n, "--q0", "one per DOF");
    if (!values) return bad(err, values.error());
    pose.q = std::move(values).value();
    clamp_to_limits(s, pose.q);
    forward_kinematics(s, pose);
  }

  // --solver: another method (solvers.hpp) given the same constraints, settings and weights
  const std::string solver_name = args.get("solver").value_or("dls");
  Result<std::unique_ptr<Solver>> other = make_solver(solver_name, s);
  if (!other) return bad(err, "--solver: " + other.error());
  if ((solver_name == "ccd" || solver_name == "fabrik") && s.dof_count() > kMaxSweepDof)
    return bad(err, "--solver " + solver_name + ": at most " + std::to_string(kMaxSweepDof) +
                        " DOF (its sweeps cost DOF^2 per iteration), the model has " +
                        std::to_string(s.dof_count()));
  if (solver_name != "dls") {
    if (args.has("rest-pull") || args.has("budget-ms") || args.has("restarts"))
      return bad(err, "--solver " + solver_name +
                          ": --rest-pull, --restarts and --budget-ms are dls options");
    if (solver.constraints().any_held())
      return bad(err, "--solver " + solver_name +
                          ": --hold and --hold-orient need dls (the other methods solve every "
                          "constraint as pulled)");
    Solver& o = **other;
    o.settings().damping = settings.damping;
    o.settings().tolerance = settings.tolerance;
    o.settings().max_iterations = settings.max_iterations;
    o.constraints() = solver.constraints();
    o.set_weights(solver.weights());
    if (const std::string why = o.unsupported(); !why.empty()) return bad(err, "--solver: " + why);
  }

  // the solve itself, timed without loading
  const auto start = std::chrono::steady_clock::now();
  const SolveResult result = solver_name == "dls" ? solver.solve(pose) : (*other)->solve(pose);
  const auto stop = std::chrono::steady_clock::now();
  const double time_us = std::chrono::duration<double, std::micro>(stop - start).count();

  if (args.has("json")) {
    JsonWriter j;
    j.begin_object().key("q").numbers(pose.q);
    j.key("solver").value(solver_name);
    j.key("converged").value(result.converged).key("iterations").value(result.iterations);
    j.key("residual").value(result.residual).key("time_us").value(time_us);
    j.key("attempts").value(result.attempts);
    j.key("pins").begin_array();
    for (const Pin& pin : solver.constraints().pins) {
      const Vec3 reached = point_world(pose, pin.link, pin.p_body);
      const double t[3] = {pin.target.x, pin.target.y, pin.target.z};
      const double r[3] = {reached.x, reached.y, reached.z};
      j.begin_object().key("link").value(s.link(pin.link).name);
      j.key("held").value(pin.held);
      j.key("target").numbers(t).key("reached").numbers(r).end_object();
    }
    j.end_array();
    if (solver.constraints().com.enabled) {
      const Vec3 c = center_of_mass(s, pose);
      const double com[3] = {c.x, c.y, c.z};
      j.key("com").numbers(com);
    }
    j.end_object();
    Result<std::string> text = j.text();
    if (!text) {
      err << "marionette solve: " << text.error() << '\n';
      return kExitFailure;
    }
    out << *text << '\n';
  } else {
    char line[160];
    std::snprintf(line, sizeof line,
                  "%s after %d iterations (%d attempt%s), residual %.3g m, %.1f us\n",
                  result.converged ? "converged" : "did not converge", result.iterations,
                  result.attempts, result.attempts == 1 ? "" : "s", result.residual, time_us);
    out << line << "q:";
    for (std::size_t k = 0; k < n; ++k) out << (k ? "," : " ") << format_number(pose.q[k]);
    out << '\n';
  }
  return kExitOk;
}

}  // namespace

Command solve_command() {
  Command command{
      "solve",
      "inverse kinematics: solve pins (and the COM's xy) with damped least squares",
      "marionette solve --model FILE --pin LINK:lx,ly,lz=wx,wy,wz [--pin ...] [options] [--json]\n"
      "       marionette solve --model FILE --batch PROBLEMS.jsonl [--threads N] [options]",
      "Moves the points lx,ly,lz (in LINK's frame: a URDF link frame) to the world targets\n"
      "wx,wy,wz with damped least squares (or the --solver method), from --q0 (default: the\n"
      "rest pose), until every constraint is within --tol metres or --iterations steps have\n"
      "run. --hold and --hold-orient constraints are solved first and --pin / --orient ones in\n"
      "what they leave free, so a pulled target out of reach never moves a held point. Exit\n"
      "status 0 whether or not it converged (the output says which); 2 for bad input.\n"
      "With --batch FILE it solves one problem per line of FILE (a JSON object: pins,\n"
      "orientations, com_xy, q0, hold, base, tip) on --threads threads and prints one JSON\n"
      "answer per line in input order (line, q, converged, iterations, residual, attempts). The\n"
      "answers do not depend on the thread count or the machine's speed (random restarts are\n"
      "a seeded count, not a clock) unless --budget-ms is given.",
      with_model_load_options(
          {{"model", "FILE",
            "model file (.model, .urdf, .bvh, .gltf, ...), or a bundled model's name (arm2)", false,
            true},
           {"pin", "LINK:lx,ly,lz=wx,wy,wz", "pull a point of LINK toward a world target", true},
           {"hold", "LINK:lx,ly,lz=wx,wy,wz",
            "hold a point of LINK at a world target: solved first, so no --pin moves it", true},
           {"orient", "LINK=rx,ry,rz", "also pull LINK's world orientation (a rotation vector)",
            true},
           {"hold-orient", "LINK=rx,ry,rz", "hold LINK's world orientation (solved first)", true},
           {"com-xy", "x,y", "also hold the centre of mass's floor projection at x,y"},
           {"tip", "LINK",
            "move only the chain from --base (default: the root) down to LINK; every other DOF is "
            "held still (TRAC-IK's chain_start and chain_end)"},
           {"base", "LINK", "the chain's first link, its own joint excluded (needs --tip)"},
           {"rest-pull", "G",
            "pull redundant DOF toward the rest pose, G in [0, 1] per step (default 0)"},
           {"restarts", "N",
            "random restarts when the solve stalls (default " +
                std::to_string(kDefaultMaxRestarts) +
                ", seeded: the same answer on every machine; 0 = none)"},
           {"budget-ms", "MS",
            "restart until this much wall-clock time is spent instead of --restarts times "
            "(default 0 = off; the answer then depends on the machine's speed)"},
           {"solver", "NAME",
            "IK method: dls (default), transpose, pinv, sdls, ccd or fabrik (see 'marionette "
            "compare'); ccd and fabrik take at most " +
                std::to_string(kMaxSweepDof) + " DOF"},
           {"damping", "D", "damping delta (default: the model's recommendation)"},
           {"weights", "w1,w2,...", "joint weights, one per DOF (heavier moves less; default 1)"},
           {"q0", "a,b,...", "starting joint values, one per DOF (default: rest pose)"},
           {"iterations", "N",
            "iteration cap (default 1000, at most " + std::to_string(kMaxSolveIterations) + ")"},
           {"tol", "T", "convergence tolerance in metres (default 1e-9)"},
           {"json", "", "print JSON (the --hold pins first, each with \"held\")"}}),
      run};
  for (OptionSpec& o : batch_options()) command.options.push_back(std::move(o));
  return command;
}

}  // namespace marionette::cli
