// marionette damping-study: which damping delta suits each character (assignment 2.3: "What values
// of delta give the best results for your characters?").
//
// The step studied is the window's: dtheta = W^-1 J^T (J W^-1 J^T + delta I)^-1 dp (or its N x N
// form, dls.hpp), with the error-decrease guard, PosingSession::kDefaultIkSteps steps per 1/60 s
// frame while the target moves. Delta has units of length^2 (the rows are positions), so a
// character L metres across needs about L^2 times the damping of a 1 m one: every delta is also
// reported as delta / L^2, L = Skeleton::characteristic_length().
//
// Per model the pins are its end effectors (end_effectors.hpp); the dragged one is the pin that
// roams most (largest spread, target_paths.hpp), the others are held where they are at rest (as a
// user pins the feet and drags a hand). Three drag paths, each blended in from the pin's rest
// position (smoothstep over kLeadIn) and followed by --hold frames with the target still:
//   reachable    the dragged target on its seeded sinusoid (target_paths.hpp: mostly within reach)
//   unreachable  the target slides out to kFarLengths lengths beyond reach over the drag
//   singular     the target oscillates radially by +-kSingularAmplitude L (and sideways by as
//                much) across p*, the point the pin reaches when stretched toward the unreachable
//                target: the limb straightens and bends again, through the singular straight pose
// Measured per (model, path, delta): the largest pin error per frame, mean and max over the drag
// frames and at the end of the hold; jitter, the mean over drag frames and DOF of
// |q_f - 2 q_{f-1} + q_{f-2}| (radians; metres for slides); the pose change while the target is
// still, mean |q_f - q_{f-1}| per DOF over the last half of the hold; steps to settle, the steps
// into the hold until no DOF moves more than kStillStep per step (missing if it still moves at the
// end); and the largest joint step of the run. The recommended delta per model is in pick().
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>
#include <sstream>

#include "marionette/commandline/cli_values.hpp"
#include "marionette/commandline/command.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/formats/model_list.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/kinematics/dls.hpp"
#include "marionette/media/plot.hpp"
#include "marionette/session/posing_session.hpp"
#include "target_paths.hpp"

namespace marionette::cli {
namespace {

constexpr double kLeadIn = 1.0;                // seconds to blend a target in from the rest point
constexpr double kSingularAmplitude = 0.05;    // of the characteristic length, each way
constexpr double kSingularRadialPeriod = 2.0;  // seconds
constexpr double kSingularSidePeriod = 3.1;    // seconds
constexpr int kStretchSteps = 3000;            // steps to find the stretched point p*
constexpr double kStretchDamping = 1e-4;       // delta / L^2 while finding p*
constexpr double kStillStep = 1e-6;            // radians (metres) per step: the pose is still
constexpr double kJitterFloor = 1e-12;  // drawn as this on the log plots: rounding, not motion
// pick(): a pose at rest moves less than this per frame (slow creep at large delta stays below
// it, oscillation at small delta is far above), and a calm step moves no DOF more than this
constexpr double kCalmMotion = 1e-3;    // radians (metres) per DOF per frame
constexpr double kCalmStep = 0.1;       // radians (metres)
constexpr int kDefaultDeltaCount = 28;  // 1e-8 .. 10: three per decade
constexpr int kDefaultFrames = 600;     // 10 s of dragging per path
constexpr int kDefaultHold = 180;       // 3 s with the target still
// Upper bounds of the counts a user gives (each run is frames x steps per frame DLS steps, per
// delta, path, guard setting and model: these keep one model's sweep within hours, not years).
constexpr int kMaxDeltaCount = 1000;
constexpr int kMaxFrames = 100000;  // --frames and --hold: 28 minutes of dragging at 60 Hz
constexpr int kMaxStepsPerFrame = PosingSession::kMaxIkSteps;
// The most DOF a studied model may have (some 10^5 DLS steps per model and delta).
constexpr int kMaxDof = 1000;

enum class PathKind { kReachable, kUnreachable, kSingular };
constexpr PathKind kPaths[] = {PathKind::kReachable, PathKind::kUnreachable, PathKind::kSingular};
const char* path_name(PathKind k) {
  return k == PathKind::kReachable     ? "reachable"
         : k == PathKind::kUnreachable ? "unreachable"
                                       : "singular";
}

int bad(std::ostream& err, const std::string& message) {
  err << "marionette damping-study: " << message << '\n';
  return kExitBadInput;
}

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// A model's pins and the dragged pin's three paths.
struct Setup {
  std::vector<EndEffector> pins;
  std::vector<Vec3> rest;  // each pin's point at rest: the held targets, the drag's start
  std::size_t dragged = 0;
  TargetPaths paths;
  Vec3 stretched{0.0}, radial{0.0}, side{0.0};  // p*, and the singular path's unit directions
  double length = 1.0;

  Vec3 target(PathKind kind, double t, double drag_seconds) const {
    const Vec3 start = rest[dragged];
    if (kind == PathKind::kUnreachable) {
      const double s = smoothstep(t / drag_seconds);
      return start + s * (paths.far[dragged] - start);
    }
    Vec3 moving = paths.at(dragged, t);
    if (kind == PathKind::kSingular) {
      const double a = kSingularAmplitude * length;
      moving = stretched + radial * (a * std::sin(2.0 * kPi * t / kSingularRadialPeriod)) +
               side * (a * std::sin(2.0 * kPi * t / kSingularSidePeriod));
    }
    const double s = smoothstep(t / kLeadIn);
    return start + s * (moving - start);
  }
};

Setup make_setup(const Skeleton& s) {
  Setup u;
  u.pins = end_effectors(s);
  u.length = s.characteristic_length();
  const Pose rest(s);
  for (const EndEffector& e : u.pins) u.rest.push_back(point_world(rest, e.link, e.p_body));
  u.paths = make_paths(s, u.pins);
  for (std::size_t l = 1; l < u.pins.size(); ++l)
    if (u.paths.spread(l) > u.paths.spread(u.dragged)) u.dragged = l;

  // p*: where the dragged pin ends when stretched toward its unreachable target
  DlsSolver solver(s);
  solver.settings().damping = kStretchDamping * u.length * u.length;
  for (std::size_t l = 0; l < u.pins.size(); ++l)
    solver.constraints().pins.push_back(
        {u.pins[l].link, u.pins[l].p_body, l == u.dragged ? u.paths.far[l] : u.rest[l]});
  Pose pose(s);
  for (int i = 0; i < kStretchSteps; ++i) solver.step(pose);
  u.stretched = point_world(pose, u.pins[u.dragged].link, u.pins[u.dragged].p_body);
  const Vec3 out = u.paths.far[u.dragged] - u.stretched;
  u.radial = norm(out) > 1e-12 ? out / norm(out) : Vec3(0.0, 0.0, 1.0);
  // sideways: the pin's widest axis of motion, made perpendicular to the radial direction
  Vec3 side(0.0);
  for (const Vec3& axis : u.paths.axes[u.dragged]) {
    const Vec3 v = axis - dot(axis, u.radial) * u.radial;
    if (norm(v) > norm(side)) side = v;
  }
  u.side = norm(side) > 1e-12 ? side / norm(side) : Vec3(0.0);
  return u;
}

struct Row {
  std::string model;
  int dof = 0, pins = 0;
  double length = 0.0;
  PathKind path = PathKind::kReachable;
  bool guard = true;  // the DLS error-decrease guard
  double delta = 0.0;
  double err_mean = NAN, err_max = NAN, err_end = NAN;
  double settle_steps = NAN, jitter = NAN, still_motion = NAN, max_step = NAN;
};

struct Protocol {
  int frames = kDefaultFrames, hold = kDefaultHold,
      steps_per_frame = PosingSession::kDefaultIkSteps;
  std::vector<bool> guards = {true, false};  // on (the window's solver), off (Buss's DLS)
};

void run_path(const Skeleton& s, const Setup& u, const Protocol& p, Row& row) {
  DlsSolver solver(s);
  solver.settings().damping = row.delta;
  solver.settings().adaptive_damping = row.guard;
  Constraints& c = solver.constraints();
  for (std::size_t l = 0; l < u.pins.size(); ++l)
    c.pins.push_back({u.pins[l].link, u.pins[l].p_body, u.rest[l]});
  Pose pose(s);
  const int n = s.dof_count();
  const double drag_seconds = p.frames * kFrameTime;
  std::vector<double> q1 = pose.q, q2 = pose.q;  // the pose one and two frames ago
  double sum = 0.0, worst = 0.0, accel = 0.0, still = 0.0, biggest = 0.0, error = 0.0;
  int last_moving = -1, hold_step = 0, accel_frames = 0, still_frames = 0;
  bool moving_at_end = false;
  for (int f = 0; f < p.frames + p.hold; ++f) {
    // input: the dragged target (still during the hold)
    const bool dragging = f < p.frames;
    const double t = dragging ? (f + 1) * kFrameTime : drag_seconds;
    c.pins[u.dragged].target = u.target(row.path, t, drag_seconds);
    // update: the frame's IK steps
    for (int i = 0; i < p.steps_per_frame; ++i) {
      error = solver.step(pose);
      const double moved = solver.last_step().accepted ? solver.last_step().max_joint_step : 0.0;
      biggest = std::max(biggest, moved);
      if (!dragging) {
        if (moved > kStillStep) last_moving = hold_step;
        moving_at_end = moved > kStillStep;
        ++hold_step;
      }
    }
    // the frame's measurements
    if (dragging) {
      sum += error, worst = std::max(worst, error);
      if (f >= 2) {
        for (int k = 0; k < n; ++k) accel += std::abs(pose.q[k] - 2.0 * q1[k] + q2[k]);
        ++accel_frames;
      }
    } else if (f >= p.frames + p.hold / 2) {
      for (int k = 0; k < n; ++k) still += std::abs(pose.q[k] - q1[k]);
      ++still_frames;
    }
    q2 = q1, q1 = pose.q;
  }
  row.err_mean = p.frames > 0 ? sum / p.frames : NAN;
  row.err_max = worst;
  row.err_end = error;
  row.jitter = accel_frames > 0 && n > 0 ? accel / (accel_frames * n) : NAN;
  row.still_motion = still_frames > 0 && n > 0 ? still / (still_frames * n) : NAN;
  row.settle_steps = moving_at_end ? NAN : last_moving + 1.0;
  row.max_step = biggest;
}

// The recommended delta for one model, from the runs without the guard (Buss's plain DLS, whose
// step is all the damping controls): the smallest delta from which every larger delta of the sweep
// is calm, meaning that at the unreachable and singular targets the pose comes to rest (moves less
// than kCalmMotion per frame once the target is still) and no step near the singular pose moves a
// DOF more than kCalmStep. Below it the step oscillates or snaps near singular poses; above it the
// damping only adds lag. NaN without runs of the unguarded solver or if the largest delta is not
// calm.
double pick(const std::vector<Row>& rows, const std::string& model) {
  std::vector<double> deltas;
  for (const Row& r : rows)
    if (r.model == model && !r.guard) deltas.push_back(r.delta);
  std::sort(deltas.begin(), deltas.end());
  deltas.erase(std::unique(deltas.begin(), deltas.end()), deltas.end());
  double chosen = NAN;
  for (auto d = deltas.rbegin(); d != deltas.rend(); ++d) {
    bool calm = true;
    for (const Row& r : rows)
      if (r.model == model && !r.guard && r.delta == *d && r.path != PathKind::kReachable) {
        calm = calm && r.still_motion <= kCalmMotion;
        if (r.path == PathKind::kSingular) calm = calm && r.max_step <= kCalmStep;
      }
    if (!calm) break;
    chosen = *d;
  }
  return chosen;
}

// The table as CSV text, one row per run.
std::string csv_text(const std::vector<Row>& rows) {
  std::ostringstream f;
  f << "model,dof,pins,length_m,path,guard,delta,delta_over_L2,drag_mean_error_m,drag_max_error_m,"
       "end_error_m,settle_steps,jitter_rad,still_motion_rad,max_joint_step_rad\n";
  for (const Row& r : rows)
    f << r.model << ',' << r.dof << ',' << r.pins << ',' << csv_number(r.length) << ','
      << path_name(r.path) << ',' << (r.guard ? "on" : "off") << ',' << csv_number(r.delta) << ','
      << csv_number(r.delta / (r.length * r.length)) << ',' << csv_number(r.err_mean) << ','
      << csv_number(r.err_max) << ',' << csv_number(r.err_end) << ',' << csv_number(r.settle_steps)
      << ',' << csv_number(r.jitter) << ',' << csv_number(r.still_motion) << ','
      << csv_number(r.max_step) << '\n';
  return f.str();
}

Result<void> write_png(AtomicFile& file, const std::vector<Row>& rows,
                       const std::vector<std::string>& models, const Protocol& p) {
  struct Metric {
    double Row::*field;
    const char* title;
    const char* unit;
  };
  const Metric metrics[] = {
      {&Row::err_mean, "mean pin error while dragging", "metres"},
      {&Row::err_max, "max pin error while dragging", "metres"},
      {&Row::err_end, "pin error at the end", "metres, after the target stood still"},
      {&Row::settle_steps, "steps to settle", "after the target stops; missing: never"},
      {&Row::jitter, "jitter while dragging",
       "mean |q_f - 2q_f-1 + q_f-2| per DOF, rad (1e-12: 0)"},
      {&Row::still_motion, "motion with the target still",
       "mean |q_f - q_f-1| per DOF, rad (1e-12: 0)"},
      {&Row::max_step, "largest joint step", "radians (metres) in one step"},
  };
  // per path: a header line, then two rows of four panels
  constexpr int kCols = 4, kPanelW = 460, kPanelH = 290, kTop = 88, kHeader = 26;
  constexpr int kBlock = kHeader + 2 * kPanelH;
  const int width = kCols * kPanelW, height = kTop + 3 * kBlock;
  plot::Canvas canvas(width, height, {255, 255, 255});
  canvas.text(12, 10,
              "marionette damping-study: DLS, " + std::to_string(p.steps_per_frame) +
                  " steps per 1/60 s frame, " + std::to_string(p.frames) + " drag frames, then " +
                  std::to_string(p.hold) + " with the target still",
              {20, 20, 20}, 2);
  std::vector<plot::Series> keys;
  for (std::size_t mi = 0; mi < models.size(); ++mi)
    keys.push_back({models[mi], kModelColors[mi % 10], {}, {}, false});
  plot::legend(canvas, 12, 36, keys);
  canvas.text(12, 60,
              "solid: with the error-decrease guard (the window's solver); dashed: without "
              "(Buss's DLS). x: delta / L^2, L the character's size (first panel: delta in m^2)",
              {20, 20, 20}, 2);
  const char* const about[] = {
      "reachable path: the target on a seeded sinusoid, other pins held",
      "unreachable path: the target slides out beyond reach, then stays",
      "singular path: the target oscillates across the stretched limb's reach"};
  for (int pi = 0; pi < 3; ++pi) {
    const PathKind kind = kPaths[pi];
    const int y0 = kTop + pi * kBlock;
    canvas.fill_rect(0, y0, width, 2, {120, 120, 120});
    canvas.text(12, y0 + 6, about[pi], {20, 20, 20}, 2);
    for (int panel = 0; panel < 8; ++panel) {
      const Metric& m = metrics[panel == 0 ? 0 : panel - 1];
      const bool raw = panel == 0;
      const bool floored = m.field == &Row::jitter || m.field == &Row::still_motion;
      std::vector<plot::Series> series;
      for (std::size_t mi = 0; mi < models.size(); ++mi)
        for (bool guard : p.guards) {
          plot::Series line = keys[mi];
          line.dashed = !guard;
          for (const Row& r : rows)
            if (r.model == models[mi] && r.path == kind && r.guard == guard) {
              const double v = r.*m.field;
              line.x.push_back(raw ? r.delta : r.delta / (r.length * r.length));
              line.y.push_back(floored && std::isfinite(v) ? std::max(v, kJitterFloor) : v);
            }
          series.push_back(line);
        }
      const plot::Rect area{(panel % kCols) * kPanelW, y0 + kHeader + (panel / kCols) * kPanelH,
                            kPanelW - 8, kPanelH - 8};
      plot::line_chart(canvas, area,
                       {m.title, m.unit, true, true, raw ? "delta, m^2" : "delta / L^2", 0.0},
                       series);
    }
  }
  return canvas.write_png(file);
}

// "LO:HI:N": N log-spaced values from LO to HI (N = 1: LO alone).
Result<std::vector<double>> parse_deltas(const std::string& text) {
  const auto fail = [&] {
    return make_error("--deltas: expected LO:HI:N (0 < LO <= HI, N a positive whole number), got " +
                      marionette::quoted(text));
  };
  const std::size_t a = text.find(':'), b = a == std::string::npos ? a : text.find(':', a + 1);
  if (b == std::string::npos) return fail();
  const auto lo = parse_number_list(text.substr(0, a));
  const auto hi = parse_number_list(text.substr(a + 1, b - a - 1));
  const auto n = parse_count(text.substr(b + 1));
  if (!lo || !hi || !n || lo->size() != 1 || hi->size() != 1 || *n == 0) return fail();
  if (*n > kMaxDeltaCount)
    return make_error("--deltas: at most " + std::to_string(kMaxDeltaCount) + " deltas, got " +
                      std::to_string(*n));
  for (const std::string_view part :
       {std::string_view(text).substr(0, a), std::string_view(text).substr(a + 1, b - a - 1)})
    if (Result<double> v = parse_number_arg(part, "--deltas", "a positive delta"); !v)
      return make_error(v.error());
  const double l = (*lo)[0], h = (*hi)[0];
  if (!(l > 0.0) || !(h >= l) || !std::isfinite(h)) return fail();
  std::vector<double> out;
  for (int i = 0; i < *n; ++i)
    out.push_back(*n == 1 ? l : l * std::pow(h / l, static_cast<double>(i) / (*n - 1)));
  return out;
}

int run(const ParsedArgs& args, std::ostream& out, std::ostream& err) {
  // options
  Protocol p;
  const struct {
    const char* name;
    int* value;
    int most;
  } counts[] = {{"frames", &p.frames, kMaxFrames},
                {"hold", &p.hold, kMaxFrames},
                {"steps-per-frame", &p.steps_per_frame, kMaxStepsPerFrame}};
  for (const auto& c : counts)
    if (const auto text = args.get(c.name)) {
      const auto v = parse_count(*text);
      if (!v || *v == 0 || *v > c.most)
        return bad(err, std::string("--") + c.name + ": expected a whole number from 1 to " +
                            std::to_string(c.most) + ", got " + marionette::quoted(*text));
      *c.value = *v;
    }
  if (p.frames < 3) return bad(err, "--frames: at least 3 frames are needed to measure jitter");
  if (p.hold < 2) return bad(err, "--hold: at least 2 frames are needed");
  if (const auto g = args.get("guard")) {
    if (*g != "on" && *g != "off" && *g != "both")
      return bad(err, "--guard: expected 'on', 'off' or 'both', got " + marionette::quoted(*g));
    if (*g != "both") p.guards = {*g == "on"};
  }
  std::vector<double> deltas = *parse_deltas("1e-8:10:" + std::to_string(kDefaultDeltaCount));
  if (const auto d = args.get("deltas")) {
    auto parsed = parse_deltas(*d);
    if (!parsed) return bad(err, parsed.error());
    deltas = std::move(parsed).value();
  }
  std::vector<std::string> model_args;
  if (const auto list = args.get("models")) {
    model_args = split_commas(*list);
  } else {
    // the bundled characters, in number-key order
    Result<ModelList> bundled = load_model_list(bundled_models_dir() / "bundled.list");
    if (!bundled) return bad(err, bundled.error());
    for (const ModelListEntry& e : bundled->entries) model_args.push_back(e.path.string());
  }
  if (model_args.empty()) return bad(err, "--models: no models to study");
  std::vector<Model> models;
  std::vector<std::string> names;
  for (const std::string& a : model_args) {
    Result<Model> m = load_model_arg(a);
    if (!m) return bad(err, m.error());
    if (m->skeleton.dof_count() > kMaxDof)
      return bad(err, a + ": " + std::to_string(m->skeleton.dof_count()) +
                          " DOF; damping-study takes models of at most " + std::to_string(kMaxDof));
    if (end_effectors(m->skeleton).empty()) return bad(err, a + ": no end effector to pin");
    names.push_back(std::filesystem::path(a).stem().string());
    models.push_back(std::move(m).value());
  }
  const std::filesystem::path csv = args.get("out-csv").value_or("media/damping.csv");
  const std::filesystem::path png = args.get("out-png").value_or("media/damping.png");
  // the outputs can be written, found before the runs (a failure to write exits with 1)
  for (const auto& file : {csv, png}) {
    std::error_code ec;
    if (file.has_parent_path()) std::filesystem::create_directories(file.parent_path(), ec);
    if (ec) {
      err << "marionette damping-study: " << file.string() << ": " << ec.message() << '\n';
      return kExitFailure;
    }
  }
  Result<AtomicFile> csv_file = AtomicFile::create(csv);
  Result<AtomicFile> png_file = csv_file ? AtomicFile::create(png) : make_error("");
  if (!csv_file || !png_file) {
    err << "marionette damping-study: " << (csv_file ? png_file.error() : csv_file.error()) << '\n';
    return kExitFailure;
  }

  // the runs
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  std::vector<Row> rows;
  for (std::size_t mi = 0; mi < models.size(); ++mi) {
    const auto model_start = Clock::now();
    const Skeleton& s = models[mi].skeleton;
    const Setup u = make_setup(s);
    for (bool guard : p.guards)
      for (PathKind kind : kPaths)
        for (double delta : deltas) {
          Row r;
          r.model = names[mi], r.dof = s.dof_count(), r.pins = static_cast<int>(u.pins.size());
          r.length = u.length, r.path = kind, r.guard = guard, r.delta = delta;
          run_path(s, u, p, r);
          rows.push_back(r);
        }
    char line[160];
    std::snprintf(line, sizeof line, "marionette damping-study: %s (%zu/%zu): %zu runs, %.1f s\n",
                  names[mi].c_str(), mi + 1, models.size(), 3 * deltas.size() * p.guards.size(),
                  std::chrono::duration<double>(Clock::now() - model_start).count());
    err << line << std::flush;
  }
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();

  // outputs
  Result<void> written = csv_file->write(csv_text(rows));
  if (written) written = csv_file->commit();
  if (!written) {
    err << "marionette damping-study: " << written.error() << '\n';
    return kExitFailure;
  }
  out << "wrote " << csv.string() << '\n';
  written = write_png(*png_file, rows, names, p);
  if (!written) {
    err << "marionette damping-study: " << written.error() << '\n';
    return kExitFailure;
  }
  out << "wrote " << png.string() << '\n';

  // the summary: per model, the recommended delta and the numbers behind it
  const auto find = [&](const std::string& model, PathKind path, bool guard, double delta) {
    for (const Row& r : rows)
      if (r.model == model && r.path == path && r.guard == guard && r.delta == delta) return &r;
    return static_cast<const Row*>(nullptr);
  };
  const auto field = [](const Row* r, double Row::*f) { return r ? r->*f : NAN; };
  char line[240];
  out << "recommended delta per model: the smallest delta from which DLS without the guard comes\n"
         "to rest at the unreachable and singular targets and steps no DOF more than 0.1 near the\n"
         "singular pose. below / at: that motion (rad per DOF per frame) one delta smaller / at\n"
         "delta; below_step: that largest step one delta smaller; reach_err / best: mean pin "
         "error\n"
         "dragging on the reachable path with the guard, at delta / the best of the sweep;\n"
         "sing_step / at_tiny: largest joint step on the singular path with the guard, at delta /\n"
         "at the smallest delta\n";
  std::snprintf(line, sizeof line, "%-11s %6s %9s %9s %9s %9s %10s %9s %9s %9s %9s\n", "model",
                "L_m", "delta", "delta/L^2", "below", "at", "below_step", "reach_err", "best",
                "sing_step", "at_tiny");
  out << line;
  for (const std::string& model : names) {
    const double chosen = pick(rows, model);
    if (!std::isfinite(chosen)) {
      out << model
          << ": no recommendation (needs runs without the guard, calm at the largest delta)\n";
      continue;
    }
    double below = NAN, tiny = INFINITY, best = INFINITY, length = 1.0;
    for (const Row& r : rows)
      if (r.model == model && r.guard) {
        tiny = std::min(tiny, r.delta), length = r.length;
        if (r.path == PathKind::kReachable) best = std::min(best, r.err_mean);
        if (r.delta < chosen && !(below >= r.delta)) below = r.delta;
      }
    const double below_motion =
        std::max(field(find(model, PathKind::kUnreachable, false, below), &Row::still_motion),
                 field(find(model, PathKind::kSingular, false, below), &Row::still_motion));
    const double at_motion =
        std::max(field(find(model, PathKind::kUnreachable, false, chosen), &Row::still_motion),
                 field(find(model, PathKind::kSingular, false, chosen), &Row::still_motion));
    std::snprintf(line, sizeof line,
                  "%-11s %6.3f %9.3g %9.3g %9.3g %9.3g %10.3g %9.3g %9.3g %9.3g %9.3g\n",
                  model.c_str(), length, chosen, chosen / (length * length), below_motion,
                  at_motion, field(find(model, PathKind::kSingular, false, below), &Row::max_step),
                  field(find(model, PathKind::kReachable, true, chosen), &Row::err_mean), best,
                  field(find(model, PathKind::kSingular, true, chosen), &Row::max_step),
                  field(find(model, PathKind::kSingular, true, tiny), &Row::max_step));
    out << line;
  }
  std::snprintf(line, sizeof line, "%zu runs in %.1f s\n", rows.size(), seconds);
  out << line;
  return kExitOk;
}

}  // namespace

Command damping_study_command() {
  return {
      "damping-study",
      "sweep the DLS damping delta on seeded drag paths per model; CSV, PNG, recommendation",
      "marionette damping-study [--models a,b,...] [--deltas LO:HI:N] [--out-csv FILE] "
      "[--out-png FILE] [options]",
      "For each model (default: the bundled characters of models/bundled.list) and each delta,\n"
      "drags the end effector that roams most (the others pinned where they rest) as the window\n"
      "does, a few DLS steps per 1/60 s frame, along three seeded paths: reachable (a sinusoid),\n"
      "unreachable (out beyond reach) and singular (across the straightened limb's reach).\n"
      "Measures pin error (mean and max while dragging, at the end), steps to settle once the\n"
      "target stops, jitter (mean |q_f - 2 q_f-1 + q_f-2|), motion while the target is still and\n"
      "the largest joint step; reports delta also as delta / L^2 (L the model's size), picks a\n"
      "delta per model, and writes the CSV and the PNG (one panel per metric and path).",
      {{"models", "a,b,...",
        "bundled names or files (default: models/bundled.list; each of at most " +
            std::to_string(kMaxDof) + " DOF)"},
       {"deltas", "LO:HI:N",
        "N log-spaced deltas, m^2 (default 1e-8:10:" + std::to_string(kDefaultDeltaCount) +
            "; N at most " + std::to_string(kMaxDeltaCount) + ")"},
       {"out-csv", "FILE", "the table (default media/damping.csv)"},
       {"out-png", "FILE", "the plots (default media/damping.png)"},
       {"frames", "N",
        "drag frames per path (default " + std::to_string(kDefaultFrames) + ", at most " +
            std::to_string(kMaxFrames) + ")"},
       {"hold", "N",
        "frames with the target still after the drag (default " + std::to_string(kDefaultHold) +
            ", at most " + std::to_string(kMaxFrames) + ")"},
       {"steps-per-frame", "N",
        "DLS steps per frame (default " + std::to_string(PosingSession::kDefaultIkSteps) +
            ", the window's; at most " + std::to_string(kMaxStepsPerFrame) + ")"},
       {"guard", "on|off|both",
        "runs with the DLS error-decrease guard (the window's), without, or both (default)"}},
      run};
}

}  // namespace marionette::cli
