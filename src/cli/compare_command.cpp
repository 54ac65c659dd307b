// marionette compare: the IK solvers of solvers.hpp side by side, after the protocol of Buss's IK
// demo [Bus04, BK05]: targets moving on fixed sinusoids, a warm-up and a scored run of fixed step
// counts, one solver step per frame, and a sweep of the DLS damping delta.
//
// Per model, the pins are its end effectors (end_effectors.hpp: the tips of its leaf links; fabrik
// applies only to serial chains, which have exactly one). Per (model, solver):
//   tracking  pin l's target moves on its seeded sinusoid (target_paths.hpp), mostly within
//             reach (arm2's leave it at times), so this measures accuracy and lag, and the hold
//             below what happens out of reach. T advances kFrameTime per step. From the rest
//             pose, --warmup steps, then --steps scored ones: mean and max over them of the
//             largest pin error, and the median of the solver's own time per step.
//   jitter    then every target jumps to its unreachable point (target_paths.hpp) and stays:
//             after --hold steps to settle, the mean |dtheta| per DOF per step over --hold more
//             steps (radians; metres for slides), and the error left.
//   converge  --trials reachable goals (the pins where a random pose within kGoalFraction of each
//             DOF's range puts them), each solved from kBentStart radians on every DOF: how many
//             reach kConvergedTolerance within kMaxConvergeSteps steps, and the median steps.
// DLS runs twice, with its error-decrease guard (dls.hpp; the solver the window uses) and without
// it (Buss's plain DLS), and the sweep repeats both for delta = f L^2 (L the characteristic length)
// for each f of --deltas. Outputs: DIR/compare.csv (one row per run) and DIR/compare.png.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <random>
#include <sstream>

#include "marionette/commandline/cli_values.hpp"
#include "marionette/commandline/command.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/kinematics/solvers.hpp"
#include "marionette/media/plot.hpp"
#include "target_paths.hpp"

namespace marionette::cli {
namespace {

constexpr double kGoalFraction = 0.25;        // reachable goals: random poses within this of ranges
constexpr double kBentStart = 0.1;            // radians on every DOF: a non-singular start
constexpr double kConvergedTolerance = 1e-6;  // metres
constexpr int kMaxConvergeSteps = 3000;
// Upper bounds of the counts a user gives (per solver and model; the defaults take seconds).
constexpr int kMaxSteps = 100000;  // --warmup, --steps, --hold: 28 minutes of frames at 60 Hz
constexpr int kMaxTrials = 1000;
constexpr std::size_t kMaxDeltas = 100;  // --deltas factors
// The most DOF a compared model may have: every solver runs on it, the dense ones (pinv, sdls)
// and the DOF^2 sweeps (ccd, fabrik) too, a few thousand steps each.
constexpr int kMaxDof = 1000;

int bad(std::ostream& err, const std::string& message) {
  err << "marionette compare: " << message << '\n';
  return kExitBadInput;
}

// One row of the comparison.
struct Row {
  std::string model, solver, run;  // run: "main" or "sweep"
  std::string guard;               // dls only: "on" or "off" (its error-decrease guard)
  int dof = 0, pins = 0;
  double damping = NAN;  // dls only
  double track_mean = NAN, track_max = NAN, jitter = NAN, hold_error = NAN;
  int converged = 0, trials = 0;
  double median_steps = NAN, time_us = NAN;
  std::string note;
  std::vector<double> track_series;  // the scored run's errors, for the plot
};

struct Protocol {
  int warmup = 300, steps = 1200, hold = 300, trials = 10;
};

using Clock = std::chrono::steady_clock;

// Builds a fresh solver with the model's settings; the error message if it does not apply.
Result<std::unique_ptr<Solver>> fresh_solver(std::string_view name, const Model& m, double damping,
                                             bool guard) {
  Result<std::unique_ptr<Solver>> s = make_solver(name, m.skeleton);
  if (s) (*s)->settings().damping = damping, (*s)->settings().adaptive_damping = guard;
  return s;
}

void run_tracking(const Model& m, std::string_view name, double damping, bool guard,
                  const std::vector<EndEffector>& pins, const TargetPaths& paths, const Protocol& p,
                  Row& row) {
  const Skeleton& s = m.skeleton;
  auto solver = std::move(fresh_solver(name, m, damping, guard)).value();
  Constraints& c = solver->constraints();
  for (const EndEffector& e : pins) c.pins.push_back({e.link, e.p_body, Vec3(0.0)});
  Pose pose(s);
  double sum = 0.0, worst = 0.0;
  std::vector<double> seconds;
  for (int i = 0; i < p.warmup + p.steps; ++i) {
    const double t = (i + 1) * kFrameTime;
    for (std::size_t l = 0; l < pins.size(); ++l) c.pins[l].target = paths.at(l, t);
    const auto start = Clock::now();
    const double e = solver->step(pose);
    const auto stop = Clock::now();
    if (i < p.warmup) continue;
    seconds.push_back(std::chrono::duration<double>(stop - start).count());
    sum += e;
    worst = std::max(worst, e);
    row.track_series.push_back(e);
  }
  row.track_mean = p.steps > 0 ? sum / p.steps : NAN;
  row.track_max = worst;
  // the median: robust to the process being descheduled mid-step
  if (!seconds.empty()) {
    std::nth_element(seconds.begin(), seconds.begin() + seconds.size() / 2, seconds.end());
    row.time_us = 1e6 * seconds[seconds.size() / 2];
  }

  // hold: unreachable targets that stay put
  for (std::size_t l = 0; l < pins.size(); ++l) c.pins[l].target = paths.far[l];
  for (int i = 0; i < p.hold; ++i) solver->step(pose);
  double motion = 0.0, error = 0.0;
  std::vector<double> before;
  for (int i = 0; i < p.hold; ++i) {
    before = pose.q;
    error = solver->step(pose);
    for (int k = 0; k < s.dof_count(); ++k) motion += std::abs(pose.q[k] - before[k]);
  }
  row.jitter = p.hold > 0 && s.dof_count() > 0 ? motion / (p.hold * s.dof_count()) : NAN;
  row.hold_error = error;
}

void run_convergence(const Model& m, std::string_view name, double damping, bool guard,
                     const std::vector<EndEffector>& pins, const Protocol& p, Row& row) {
  const Skeleton& s = m.skeleton;
  std::mt19937 rng(kSeed + 1);
  std::vector<int> steps;
  row.trials = p.trials;
  for (int trial = 0; trial < p.trials; ++trial) {
    // the goal, and a fresh solver from the bent start
    Pose goal(s);
    goal.q = random_pose(s, rng, kGoalFraction, /*hold_root=*/false);
    forward_kinematics(s, goal);
    auto solver = std::move(fresh_solver(name, m, damping, guard)).value();
    for (const EndEffector& e : pins)
      solver->constraints().pins.push_back({e.link, e.p_body, point_world(goal, e.link, e.p_body)});
    Pose pose(s);
    for (double& v : pose.q) v = kBentStart;
    clamp_to_limits(s, pose.q);
    forward_kinematics(s, pose);
    double e = solver->residual(pose);
    int n = 0;
    while (e > kConvergedTolerance && n < kMaxConvergeSteps) e = solver->step(pose), ++n;
    if (e <= kConvergedTolerance) steps.push_back(n);
  }
  row.converged = static_cast<int>(steps.size());
  if (!steps.empty()) {
    std::sort(steps.begin(), steps.end());
    const std::size_t h = steps.size() / 2;
    row.median_steps = steps.size() % 2 ? steps[h] : 0.5 * (steps[h - 1] + steps[h]);
  }
}

// The table as CSV text, one row per run.
std::string csv_text(const std::vector<Row>& rows) {
  std::ostringstream f;
  f << "model,dof,pins,solver,run,dls_guard,damping,track_mean_error_m,track_max_error_m,jitter_"
       "rad,"
       "hold_error_m,converged,trials,median_steps,time_per_step_us,note\n";
  for (const Row& r : rows) {
    f << r.model << ',' << r.dof << ',' << r.pins << ',' << r.solver << ',' << r.run << ','
      << r.guard << ',' << csv_number(r.damping) << ',' << csv_number(r.track_mean) << ','
      << csv_number(r.track_max) << ',' << csv_number(r.jitter) << ',' << csv_number(r.hold_error)
      << ',' << (r.trials ? std::to_string(r.converged) : "") << ','
      << (r.trials ? std::to_string(r.trials) : "") << ',' << csv_number(r.median_steps) << ','
      << csv_number(r.time_us) << ",\"" << r.note << "\"\n";
  }
  return f.str();
}

const plot::Color kSeriesColors[] = {{31, 119, 180}, {255, 127, 14},  {44, 160, 44},
                                     {214, 39, 40},  {148, 103, 189}, {140, 86, 75},
                                     {23, 190, 207}, {127, 127, 127}};
// Drawn as zero on the log plots: joint motion this small is rounding, not jitter.
constexpr double kJitterFloor = 1e-12;  // radians per DOF per step

// A bar series of the main runs: a solver, and for dls which guard setting.
struct Key {
  std::string solver, guard, label;
};

Result<void> write_png(AtomicFile& file, const std::vector<Row>& rows,
                       const std::vector<std::string>& models,
                       const std::vector<std::string>& solvers, const Protocol& p) {
  constexpr int kWidth = 1800, kHeight = 1060, kCols = 4, kTop = 76;
  plot::Canvas canvas(kWidth, kHeight, {255, 255, 255});
  canvas.text(12, 10,
              "marionette compare: targets on sinusoids, 1 step per frame, " +
                  std::to_string(p.warmup) + " warm-up and " + std::to_string(p.steps) +
                  " scored steps; then out of reach for 2 x " + std::to_string(p.hold) + "; then " +
                  std::to_string(p.trials) + " reachable goals",
              {20, 20, 20}, 2);
  const int panel_w = kWidth / kCols, panel_h = (kHeight - kTop) / 2;
  auto panel = [&](int i) {
    return plot::Rect{(i % kCols) * panel_w, kTop + (i / kCols) * panel_h, panel_w - 8,
                      panel_h - 8};
  };

  std::vector<Key> keys;
  for (const std::string& name : solvers) {
    keys.push_back({name, name == "dls" ? "on" : "", name});
    if (name == "dls") keys.push_back({name, "off", "dls, no guard"});
  }
  auto series_of = [&](double Row::*field) {
    std::vector<plot::Series> out;
    for (std::size_t ki = 0; ki < keys.size(); ++ki) {
      plot::Series s{keys[ki].label, kSeriesColors[ki % 8], {}, {}, false};
      for (const std::string& model : models) {
        double v = NAN;
        for (const Row& r : rows)
          if (r.run == "main" && r.model == model && r.solver == keys[ki].solver &&
              r.guard == keys[ki].guard)
            v = r.*field;
        s.y.push_back(v);
      }
      out.push_back(s);
    }
    return out;
  };
  plot::legend(canvas, 12, 34, series_of(&Row::track_mean));
  plot::bar_chart(canvas, panel(0), {"mean pin error, tracking", "metres", true, false, "", 0.0},
                  models, series_of(&Row::track_mean));
  plot::bar_chart(canvas, panel(1), {"max pin error, tracking", "metres", true, false, "", 0.0},
                  models, series_of(&Row::track_max));
  plot::bar_chart(canvas, panel(2),
                  {"jitter at unreachable targets",
                   "mean |dtheta| per DOF per step, radians (below 1e-12 drawn as 0)", true, false,
                   "", kJitterFloor},
                  models, series_of(&Row::jitter));
  plot::bar_chart(canvas, panel(3),
                  {"steps to converge (median)",
                   "reachable goals, to " + plot::tick_label(kConvergedTolerance) +
                       " m; missing: none converged",
                   true, false, "", 0.0},
                  models, series_of(&Row::median_steps));
  plot::bar_chart(
      canvas, panel(4),
      {"time per step (median)", "microseconds, on a shared 2-core machine", true, false, "", 0.0},
      models, series_of(&Row::time_us));

  // the DLS sweep, one line per model: solid with the guard, dashed without
  std::vector<plot::Series> sweep_error, sweep_jitter;
  for (std::size_t mi = 0; mi < models.size(); ++mi)
    for (const char* guard : {"on", "off"}) {
      plot::Series e{models[mi], kModelColors[mi % 10], {}, {}, guard[1] == 'f'};
      plot::Series j = e;
      for (const Row& r : rows)
        if (r.run == "sweep" && r.model == models[mi] && r.guard == guard) {
          e.x.push_back(r.damping), e.y.push_back(r.track_mean);
          j.x.push_back(r.damping), j.y.push_back(std::max(r.jitter, kJitterFloor));
        }
      sweep_error.push_back(e);
      sweep_jitter.push_back(j);
    }
  const std::string sweep_note = "solid: guard on, dashed: off";
  plot::line_chart(
      canvas, panel(5),
      {"dls sweep: mean pin error", "metres; " + sweep_note, true, true, "damping delta, m^2", 0.0},
      sweep_error);
  plot::line_chart(canvas, panel(6),
                   {"dls sweep: jitter", "radians per DOF per step (1e-12: zero); " + sweep_note,
                    true, true, "damping delta, m^2", 0.0},
                   sweep_jitter);
  std::vector<plot::Series> model_keys;
  for (std::size_t mi = 0; mi < models.size(); ++mi)
    model_keys.push_back({models[mi], kModelColors[mi % 10], {}, {}, false});
  canvas.text(12, 56, "dls sweep lines:", {20, 20, 20}, 2);
  plot::legend(canvas, 12 + plot::Canvas::text_width("dls sweep lines:", 2) + 16, 56, model_keys);

  // one model's error over the scored run, per solver
  const std::string shown = std::find(models.begin(), models.end(), "chain10") != models.end()
                                ? "chain10"
                                : models.front();
  std::vector<plot::Series> series;
  for (std::size_t ki = 0; ki < keys.size(); ++ki)
    for (const Row& r : rows)
      if (r.run == "main" && r.model == shown && r.solver == keys[ki].solver &&
          r.guard == keys[ki].guard && !r.track_series.empty()) {
        plot::Series s{keys[ki].label, kSeriesColors[ki % 8], {}, r.track_series, false};
        for (std::size_t i = 0; i < r.track_series.size(); ++i)
          s.x.push_back(static_cast<double>(p.warmup + i + 1));
        series.push_back(s);
      }
  plot::line_chart(
      canvas, panel(7),
      {shown + ": largest pin error while tracking", "metres", true, false, "step", 0.0}, series);
  return canvas.write_png(file);
}

int run(const ParsedArgs& args, std::ostream& out, std::ostream& err) {
  // options
  Protocol p;
  const struct {
    const char* name;
    int* value;
    bool zero_ok;
    int most;
  } counts[] = {{"warmup", &p.warmup, true, kMaxSteps},
                {"steps", &p.steps, false, kMaxSteps},
                {"hold", &p.hold, false, kMaxSteps},
                {"trials", &p.trials, true, kMaxTrials}};
  for (const auto& c : counts)
    if (const auto text = args.get(c.name)) {
      const auto v = parse_count(*text);
      if (!v || (*v == 0 && !c.zero_ok) || *v > c.most)
        return bad(err, std::string("--") + c.name + ": expected a whole number from " +
                            (c.zero_ok ? "0" : "1") + " to " + std::to_string(c.most) + ", got " +
                            marionette::quoted(*text));
      *c.value = *v;
    }
  std::vector<double> factors = {1e-6, 1e-5, 1e-4, 1e-3, 1e-2, 1e-1};
  if (const auto d = args.get("deltas")) {
    Result<std::vector<double>> v = parse_number_list_arg(*d, "--deltas", "a positive number");
    if (!v) return bad(err, v.error());
    if (v->empty())
      return bad(err, "--deltas: expected comma-separated positive numbers, got " +
                          marionette::quoted(*d));
    if (v->size() > kMaxDeltas)
      return bad(err, "--deltas: at most " + std::to_string(kMaxDeltas) + " factors, got " +
                          std::to_string(v->size()));
    for (double f : *v)
      if (!(f > 0.0)) return bad(err, "--deltas: every factor must be positive");
    factors = *v;
  }
  std::vector<std::string> solvers;
  if (const auto list = args.get("solvers")) {
    solvers = split_commas(*list);
    for (const std::string& name : solvers)
      if (std::find(solver_names().begin(), solver_names().end(), name) == solver_names().end()) {
        std::string known;
        for (std::string_view n : solver_names())
          known += (known.empty() ? "" : ", ") + std::string(n);
        return bad(err, "--solvers: unknown solver " + marionette::quoted(name) +
                            " (solvers: " + known + ")");
      }
  } else {
    for (std::string_view n : solver_names()) solvers.emplace_back(n);
  }
  std::vector<std::string> model_args;
  if (const auto list = args.get("models")) {
    model_args = split_commas(*list);
  } else {
    // every character file in the bundled models directory, by name
    std::error_code ec;
    for (const auto& e : std::filesystem::directory_iterator(bundled_models_dir(), ec)) {
      const std::string ext = e.path().extension().string();
      if (ext == ".model" || ext == ".urdf") model_args.push_back(e.path().string());
    }
    std::sort(model_args.begin(), model_args.end());
  }
  if (model_args.empty()) return bad(err, "--models: no models to compare");
  std::vector<Model> models;
  std::vector<std::string> model_names;
  for (const std::string& a : model_args) {
    Result<Model> m = load_model_arg(a);
    if (!m) return bad(err, m.error());
    if (m->skeleton.dof_count() > kMaxDof)
      return bad(err, a + ": " + std::to_string(m->skeleton.dof_count()) +
                          " DOF; compare takes models of at most " + std::to_string(kMaxDof));
    model_names.push_back(std::filesystem::path(a).stem().string());
    models.push_back(std::move(m).value());
  }
  // the outputs can be written, found before the runs (a failure to write exits with 1)
  const std::filesystem::path dir = args.get("out-dir").value_or("media");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir, ec)) {
    err << "marionette compare: --out-dir: " << dir.string() << ": "
        << (ec ? ec.message() : "not a directory") << '\n';
    return kExitFailure;
  }
  const std::filesystem::path csv = dir / "compare.csv", png = dir / "compare.png";
  Result<AtomicFile> csv_file = AtomicFile::create(csv);
  Result<AtomicFile> png_file = csv_file ? AtomicFile::create(png) : make_error("");
  if (!csv_file || !png_file) {
    err << "marionette compare: " << (csv_file ? png_file.error() : csv_file.error()) << '\n';
    return kExitFailure;
  }

  // the runs
  const auto start = Clock::now();
  std::vector<Row> rows;
  for (std::size_t mi = 0; mi < models.size(); ++mi) {
    const Model& m = models[mi];
    const Skeleton& s = m.skeleton;
    const std::vector<EndEffector> pins = end_effectors(s);
    if (pins.empty()) return bad(err, model_names[mi] + ": no end effector to pin");
    const TargetPaths paths = make_paths(s, pins);
    auto add = [&](const std::string& name, const std::string& run_kind, double damping,
                   bool guard) {
      Row r;
      r.model = model_names[mi], r.solver = name, r.run = run_kind;
      r.dof = s.dof_count(), r.pins = static_cast<int>(pins.size());
      if (name == "dls") r.damping = damping, r.guard = guard ? "on" : "off";
      Result<std::unique_ptr<Solver>> probe = fresh_solver(name, m, damping, guard);
      if (!probe) {
        r.note = "not applicable: " + probe.error();
      } else {
        for (const EndEffector& e : pins)
          (*probe)->constraints().pins.push_back({e.link, e.p_body, Vec3(0.0)});
        if (const std::string why = (*probe)->unsupported(); !why.empty()) {
          r.note = "not applicable: " + why;
        } else {
          run_tracking(m, name, damping, guard, pins, paths, p, r);
          run_convergence(m, name, damping, guard, pins, p, r);
        }
      }
      rows.push_back(std::move(r));
    };
    const bool with_dls = std::find(solvers.begin(), solvers.end(), "dls") != solvers.end();
    for (const std::string& name : solvers) add(name, "main", m.damping, true);
    if (with_dls) {
      add("dls", "main", m.damping, false);
      const double l2 = s.characteristic_length() * s.characteristic_length();
      for (bool guard : {true, false})
        for (double f : factors) add("dls", "sweep", f * l2, guard);
    }
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();

  // outputs
  Result<void> written = csv_file->write(csv_text(rows));
  if (written) written = csv_file->commit();
  if (!written) {
    err << "marionette compare: " << written.error() << '\n';
    return kExitFailure;
  }
  out << "wrote " << csv.string() << '\n';
  written = write_png(*png_file, rows, model_names, solvers, p);
  if (!written) {
    err << "marionette compare: " << written.error() << '\n';
    return kExitFailure;
  }
  out << "wrote " << png.string() << '\n';

  // the summary table
  char line[200];
  std::snprintf(line, sizeof line, "%-11s %-9s %-5s %-5s %9s %10s %10s %10s %6s %8s %9s\n", "model",
                "solver", "run", "guard", "damping", "mean_err", "max_err", "jitter", "conv",
                "steps", "us/step");
  out << line;
  for (const Row& r : rows) {
    const std::string guard = r.guard.empty() ? "-" : r.guard;
    if (!r.note.empty()) {
      std::snprintf(line, sizeof line, "%-11s %-9s %-5s %-5s %s\n", r.model.c_str(),
                    r.solver.c_str(), r.run.c_str(), guard.c_str(), r.note.c_str());
      out << line;
      continue;
    }
    char damping[16] = "-";
    if (std::isfinite(r.damping)) std::snprintf(damping, sizeof damping, "%.2g", r.damping);
    char conv[16];
    std::snprintf(conv, sizeof conv, "%d/%d", r.converged, r.trials);
    std::snprintf(line, sizeof line,
                  "%-11s %-9s %-5s %-5s %9s %10.3g %10.3g %10.3g %6s %8.0f %9.1f\n",
                  r.model.c_str(), r.solver.c_str(), r.run.c_str(), guard.c_str(), damping,
                  r.track_mean, r.track_max, r.jitter, conv, r.median_steps, r.time_us);
    out << line;
  }
  std::snprintf(line, sizeof line, "%zu runs in %.1f s\n", rows.size(), seconds);
  out << line;
  return kExitOk;
}

}  // namespace

Command compare_command() {
  return {
      "compare",
      "compare the IK solvers on the bundled models (Buss's demo protocol); CSV and PNG",
      "marionette compare [--models a,b,...] [--solvers a,b,...] [--out-dir DIR] [options]",
      "Runs every solver (dls, transpose, pinv, sdls, ccd, fabrik) on every model, pinning its\n"
      "end effectors: targets move on fixed sinusoids (one solver step per 1/60 s frame) for\n"
      "--warmup steps, then --steps scored ones (mean and max pin error, time per step); then\n"
      "they jump out of reach and stay (jitter: mean |dtheta| per DOF per step over --hold\n"
      "steps after --hold to settle); then --trials reachable goals from a bent start (how many\n"
      "converge to 1e-6 m, median steps). DLS is also swept over delta = f L^2 for each f of\n"
      "--deltas (L the model's size). Writes DIR/compare.csv and DIR/compare.png.",
      {{"models", "a,b,...",
        "models to compare: bundled names or files (default: every .model and .urdf in models/; "
        "each of at most " +
            std::to_string(kMaxDof) + " DOF)"},
       {"solvers", "a,b,...", "solvers to compare (default: all)"},
       {"out-dir", "DIR", "where compare.csv and compare.png go (default: media)"},
       {"warmup", "N",
        "unscored steps before the scored run (default 300, at most " + std::to_string(kMaxSteps) +
            ")"},
       {"steps", "N",
        "scored tracking steps (default 1200, at most " + std::to_string(kMaxSteps) + ")"},
       {"hold", "N",
        "steps to settle, then steps measured, at unreachable targets (default 300, at most " +
            std::to_string(kMaxSteps) + ")"},
       {"trials", "N",
        "reachable goals per solver for steps-to-converge (default 10, at most " +
            std::to_string(kMaxTrials) + ")"},
       {"deltas", "f1,f2,...",
        "DLS sweep: delta = f L^2 (default 1e-6,1e-5,...,1e-1; at most " +
            std::to_string(kMaxDeltas) + " factors)"}},
      run};
}

}  // namespace marionette::cli
