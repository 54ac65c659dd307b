// The batch: every line parsed first (a bad line is refused with its number before anything is
// solved), then the problems solved by --threads std::threads taking the next unsolved index, each
// problem by a solver of its own made for it (so its random restarts start from the same seed as
// one `marionette solve` run's, whichever thread takes it), the answers printed in input order.
// The answers do not depend on the thread count or the machine's speed: random restarts stop at
// the --iterations cap, not on a clock, unless --budget-ms asks for one.
#include "batch_solve.hpp"

#include <algorithm>
#include <atomic>
#include <ostream>
#include <string>
#include <system_error>
#include <thread>

#include "batch_problem.hpp"
#include "marionette/commandline/cli_values.hpp"
#include "marionette/commandline/command.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/formats/json_writer.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/kinematics/dls.hpp"
#include "solve_settings.hpp"

namespace marionette::cli {
namespace {

// Bounds on what a user gives: threads, problems in one file.
constexpr int kMaxThreads = 256;
constexpr std::size_t kMaxProblems = 1000000;
// Without --budget-ms the restarts have no clock: a deadline this far (ms, 11.6 days) is never met
// and the --iterations cap ends them.
constexpr double kNoDeadlineMs = 1e9;

// The options a batch takes from its lines, not the command line.
constexpr const char* kPerLine[] = {"pin", "orient", "com-xy", "q0", "weights", "tip", "base"};

int bad(std::ostream& err, const std::string& message) {
  err << "marionette solve: " << message << '\n';
  return kExitBadInput;
}

struct Line {
  int number = 0;  // 1-based, in the file
  BatchProblem problem;
};

std::string answer(const Skeleton& s, const SolverSettings& settings, const Line& line) {
  DlsSolver solver(s);
  solver.settings() = settings;
  solver.constraints() = line.problem.constraints;
  Pose pose(s);
  if (!line.problem.q0.empty()) {
    pose.q = line.problem.q0;
    clamp_to_limits(s, pose.q);
    forward_kinematics(s, pose);
  }
  const SolveResult r = solver.solve(pose);
  JsonWriter j;
  j.begin_object().key("line").value(line.number).key("q").numbers(pose.q);
  j.key("converged").value(r.converged).key("iterations").value(r.iterations);
  j.key("residual").value(r.residual).key("attempts").value(r.attempts).end_object();
  Result<std::string> text = j.text();
  return text ? *text : std::string();  // empty: the caller reports it
}

}  // namespace

std::vector<OptionSpec> batch_options() {
  return {{"batch", "FILE",
           "solve every problem of FILE, one JSON object per line (pins, orientations, com_xy, "
           "q0, hold, base, tip; README), printing one JSON answer per line in input order; at "
           "most " +
               std::to_string(kMaxProblems) + " problems"},
          {"threads", "N",
           "--batch: solve on N threads (default: every core, at most " +
               std::to_string(kMaxThreads) + "); the answers do not depend on N"}};
}

int run_batch(const ParsedArgs& args, const Model& model, std::ostream& out, std::ostream& err) {
  const Skeleton& s = model.skeleton;
  for (const char* option : kPerLine)
    if (args.has(option))
      return bad(err, "--batch: --" + std::string(option) + " belongs on each line of the file");
  if (args.get("solver").value_or("dls") != "dls") return bad(err, "--batch: solves with dls only");

  SolverSettings settings;
  settings.damping = model.damping;
  settings.restarts = true;
  settings.budget_ms = kNoDeadlineMs;
  if (Result<void> read = read_solve_settings(args, settings); !read) return bad(err, read.error());
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (const auto t = args.get("threads")) {
    const auto v = parse_count(*t);
    if (!v || *v == 0 || *v > kMaxThreads)
      return bad(err, "--threads: expected a whole number from 1 to " +
                          std::to_string(kMaxThreads) + ", got " + marionette::quoted(*t));
    threads = *v;
  }

  // every line first: a bad one is refused before anything is solved
  const std::string path = *args.get("batch");
  Result<std::string> text = read_file(path);
  if (!text) return bad(err, text.error());
  const BatchModel batch_model(model);
  std::vector<Line> lines;
  int number = 0;
  for (std::size_t at = 0; at < text->size();) {
    const std::size_t end = std::min(text->find('\n', at), text->size());
    const std::string_view line(text->data() + at, end - at);
    at = end + 1;
    ++number;
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) continue;  // blank
    if (lines.size() == kMaxProblems)
      return bad(err, path + ":" + std::to_string(number) + ": more than " +
                          std::to_string(kMaxProblems) + " problems");
    Result<BatchProblem> p = parse_batch_problem(line, batch_model);
    if (!p) return bad(err, path + ":" + std::to_string(number) + ": " + p.error());
    lines.push_back({number, std::move(p).value()});
  }

  // solve: each thread takes the next index; answers land in their own slot
  std::vector<std::string> answers(lines.size());
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t i = next++; i < lines.size(); i = next++)
      answers[i] = answer(s, settings, lines[i]);
  };
  const int spawned =
      std::min<int>(threads, static_cast<int>(std::max<std::size_t>(1, lines.size())));
  std::vector<std::thread> pool;
  for (int t = 1; t < spawned; ++t) {
    try {
      pool.emplace_back(work);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the ones running take every problem anyway
    }
  }
  work();
  for (std::thread& t : pool) t.join();

  for (std::size_t i = 0; i < answers.size(); ++i) {
    if (answers[i].empty()) {
      err << "marionette solve: " << path << ":" << lines[i].number
          << ": the answer holds a non-finite number\n";
      return kExitFailure;
    }
    out << answers[i] << '\n';
  }
  out.flush();
  if (!out) {
    err << "marionette solve: cannot write the answers to the standard output\n";
    return kExitFailure;
  }
  return kExitOk;
}

}  // namespace marionette::cli
