// marionette damping-study, run as a user would, on one small model with few deltas and frames.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "run_command.hpp"

namespace marionette {
namespace {

using test::make_temp_dir;
using test::marionette_exe;
using test::run_command;

constexpr int kDeltas = 10;  // 1e-8 .. 10: one per decade
const char* const kRun =
    " damping-study --models chain10 --deltas 1e-8:10:10 --frames 240 --hold 60";

const std::vector<std::string> kColumns = {
    "model",       "dof",          "pins",          "length_m",          "path",
    "guard",       "delta",        "delta_over_L2", "drag_mean_error_m", "drag_max_error_m",
    "end_error_m", "settle_steps", "jitter_rad",    "still_motion_rad",  "max_joint_step_rad"};

using Row = std::map<std::string, std::string>;

std::vector<Row> read_csv(const std::string& path, std::vector<std::string>& header) {
  std::ifstream f(path);
  std::vector<Row> rows;
  std::string line;
  auto cells_of = [](const std::string& text) {
    std::vector<std::string> cells;
    std::stringstream ss(text);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    if (!text.empty() && text.back() == ',') cells.emplace_back();
    return cells;
  };
  if (!std::getline(f, line)) return rows;
  header = cells_of(line);
  while (std::getline(f, line)) {
    const std::vector<std::string> cells = cells_of(line);
    Row r;
    for (std::size_t i = 0; i < header.size() && i < cells.size(); ++i) r[header[i]] = cells[i];
    rows.push_back(r);
  }
  return rows;
}

double num(const Row& r, const std::string& column) {
  const std::string& v = r.at(column);
  return v.empty() ? NAN : std::stod(v);
}

// The rows of one path and guard setting, in increasing delta (the CSV's order).
std::vector<Row> series(const std::vector<Row>& rows, const std::string& path,
                        const std::string& guard) {
  std::vector<Row> out;
  for (const Row& r : rows)
    if (r.at("path") == path && r.at("guard") == guard) out.push_back(r);
  return out;
}

class DampingStudy : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new std::string(make_temp_dir("damping"));
    result_ = new test::CommandResult(run_command(marionette_exe() + kRun + " --out-csv " + *dir_ +
                                                  "/d.csv --out-png " + *dir_ + "/d.png"));
    rows_ = new std::vector<Row>(read_csv(*dir_ + "/d.csv", *header_));
  }
  static void TearDownTestSuite() { delete dir_, delete result_, delete rows_; }
  static std::string* dir_;
  static test::CommandResult* result_;
  static std::vector<std::string>* header_;
  static std::vector<Row>* rows_;
};
std::string* DampingStudy::dir_ = nullptr;
test::CommandResult* DampingStudy::result_ = nullptr;
std::vector<std::string>* DampingStudy::header_ = new std::vector<std::string>;
std::vector<Row>* DampingStudy::rows_ = nullptr;

TEST_F(DampingStudy, WritesEveryColumnAndFiniteNumbers) {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  EXPECT_EQ(*header_, kColumns);
  // one model, two guard settings, three paths, kDeltas deltas
  ASSERT_EQ(rows_->size(), 2u * 3u * kDeltas);
  for (const Row& r : *rows_) {
    EXPECT_EQ(r.at("model"), "chain10");
    for (const std::string& c : kColumns) {
      if (c == "model" || c == "path" || c == "guard") continue;
      if (c == "settle_steps" && r.at(c).empty()) continue;  // never settled: allowed
      EXPECT_TRUE(std::isfinite(num(r, c))) << c << " in " << r.at("path") << " " << r.at("delta");
    }
    const double l = num(r, "length_m");
    EXPECT_NEAR(num(r, "delta_over_L2"), num(r, "delta") / (l * l), 1e-5 * num(r, "delta_over_L2"));
  }
  // the deltas are log-spaced from 1e-8 to 10
  const std::vector<Row> reach = series(*rows_, "reachable", "on");
  ASSERT_EQ(reach.size(), static_cast<std::size_t>(kDeltas));
  EXPECT_NEAR(num(reach.front(), "delta"), 1e-8, 1e-14);
  EXPECT_NEAR(num(reach.back(), "delta"), 10.0, 1e-4);
  EXPECT_NEAR(num(reach[1], "delta") / num(reach[0], "delta"), 10.0, 1e-3);
  // stderr: one progress line; the PNG (unless built without stb)
  EXPECT_NE(result_->err.find("marionette damping-study: chain10 (1/1): 60 runs"),
            std::string::npos)
      << result_->err;
  if (result_->err.find("built without stb_image_write") == std::string::npos) {
    std::ifstream png(*dir_ + "/d.png", std::ios::binary);
    std::string sig(8, '\0');
    png.read(sig.data(), 8);
    EXPECT_EQ(sig, std::string("\x89PNG\r\n\x1a\n", 8));
  }
}

// More damping, smaller steps: near the singular pose the largest joint step falls by orders of
// magnitude across the sweep, and without the guard it never rises by more than noise.
TEST_F(DampingStudy, LargestJointStepFallsWithDelta) {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  for (const char* guard : {"on", "off"}) {
    const std::vector<Row> s = series(*rows_, "singular", guard);
    ASSERT_EQ(s.size(), static_cast<std::size_t>(kDeltas));
    EXPECT_LT(num(s.back(), "max_joint_step_rad"), 0.1 * num(s.front(), "max_joint_step_rad"))
        << guard;
    for (const Row& r : s) EXPECT_LE(num(r, "max_joint_step_rad"), 0.25 + 1e-12);  // the cap
  }
  const std::vector<Row> off = series(*rows_, "singular", "off");
  for (std::size_t i = 1; i < off.size(); ++i)
    EXPECT_LE(num(off[i], "max_joint_step_rad"), 1.5 * num(off[i - 1], "max_joint_step_rad"))
        << "delta " << off[i].at("delta");
}

// Plain DLS with tiny delta oscillates at an unreachable target and jitters near the singular
// pose; moderate damping (1e-1 m^2, about 0.02 L^2 here) calms both. The guard keeps even tiny
// delta at rest. Tracking lags more with large delta.
TEST_F(DampingStudy, TinyDeltaJittersWithoutTheGuardModerateDeltaDoesNot) {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  const auto at = [&](const std::string& path, const std::string& guard, double delta) {
    for (const Row& r : series(*rows_, path, guard))
      if (std::abs(num(r, "delta") / delta - 1.0) < 1e-3) return r;
    ADD_FAILURE() << "no row for delta " << delta;
    return Row{};
  };
  const Row tiny = at("unreachable", "off", 1e-8), moderate = at("unreachable", "off", 1.0);
  EXPECT_GT(num(tiny, "still_motion_rad"), 1e-2);  // radians per DOF per frame: oscillating
  EXPECT_LT(num(moderate, "still_motion_rad"), 1e-6);
  EXPECT_GT(num(tiny, "jitter_rad"), 100.0 * num(moderate, "jitter_rad"));
  EXPECT_GT(num(at("singular", "off", 1e-8), "jitter_rad"),
            10.0 * num(at("singular", "off", 1.0), "jitter_rad"));
  for (const Row& r : series(*rows_, "unreachable", "on"))
    EXPECT_LT(num(r, "still_motion_rad"), 1e-3) << "guard on, delta " << r.at("delta");
  EXPECT_GT(num(at("reachable", "on", 10.0), "drag_mean_error_m"),
            100.0 * num(at("reachable", "on", 1e-4), "drag_mean_error_m"));
}

// The recommendation is one of the swept deltas, reported with delta / L^2 and the numbers behind
// it: one delta smaller, plain DLS still moves at a still target; at it, it does not.
TEST_F(DampingStudy, RecommendsADeltaPerModel) {
  ASSERT_EQ(result_->exit_code, 0) << result_->err;
  const std::string& out = result_->out;
  const std::size_t at = out.find("\nchain10 ");
  ASSERT_NE(at, std::string::npos) << out;
  std::istringstream line(out.substr(at + 1));
  std::string model;
  double length = 0, delta = 0, scaled = 0, below = 0, still = 0, below_step = 0, reach_err = 0,
         best = 0, step = 0, tiny_step = 0;
  line >> model >> length >> delta >> scaled >> below >> still >> below_step >> reach_err >> best >>
      step >> tiny_step;
  ASSERT_FALSE(line.fail()) << out;
  EXPECT_NEAR(scaled, delta / (length * length), 0.01 * scaled);
  EXPECT_GT(delta, 1e-3);  // plain DLS oscillates below it on this chain
  EXPECT_LT(delta, 10.0);
  const double decades = std::log10(delta) + 8.0;  // on the sweep's grid, 1e-8 * 10^k
  EXPECT_NEAR(decades, std::round(decades), 0.01) << delta;
  // one delta smaller: still moving (radians per DOF per frame) or a step over 0.1
  EXPECT_TRUE(below > 1e-3 || below_step > 0.1) << below << " " << below_step;
  EXPECT_LE(still, 1e-3);
  EXPECT_GE(reach_err, best);
  EXPECT_LT(step, tiny_step);  // damping shortens the steps near the singular pose
}

TEST(DampingStudyArgs, BadOptionsAreOneLineAndExitTwo) {
  const std::string prefix = marionette_exe() + " damping-study --models arm2 ";
  const struct {
    std::string args, message;
  } cases[] = {
      {"--deltas 1:0.1:5",
       "marionette damping-study: --deltas: expected LO:HI:N (0 < LO <= HI, N a positive whole "
       "number), got '1:0.1:5'\n"},
      {"--deltas 1e-8:10",
       "marionette damping-study: --deltas: expected LO:HI:N (0 < LO <= HI, N a positive whole "
       "number), got '1e-8:10'\n"},
      {"--frames 0",
       "marionette damping-study: --frames: expected a whole number from 1 to 100000, got "
       "'0'\n"},
      // every count has an upper bound (issue 17, item 16)
      {"--frames 1000000000",
       "marionette damping-study: --frames: expected a whole number from 1 to 100000, got "
       "'1000000000'\n"},
      {"--hold 1000000000",
       "marionette damping-study: --hold: expected a whole number from 1 to 100000, got "
       "'1000000000'\n"},
      {"--steps-per-frame 51",
       "marionette damping-study: --steps-per-frame: expected a whole number from 1 to 50, got "
       "'51'\n"},
      {"--deltas 1e-3:1e-1:100000000",
       "marionette damping-study: --deltas: at most 1000 deltas, got 100000000\n"},
      // every number within +-1e9 (item 3)
      {"--deltas 1e-3:1e300:3",
       "marionette damping-study: --deltas: expected a positive delta, got '1e300' (numbers are "
       "within +-1e9)\n"},
      {"--frames 2",
       "marionette damping-study: --frames: at least 3 frames are needed to measure jitter\n"},
      {"--guard maybe",
       "marionette damping-study: --guard: expected 'on', 'off' or 'both', got 'maybe'\n"},
  };
  for (const auto& c : cases) {
    const auto r = run_command(prefix + c.args + " --out-csv /dev/null --out-png /dev/null");
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_EQ(r.err, c.message) << c.args;
  }
  const auto r = run_command(marionette_exe() + " damping-study --models no_such_model");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("no_such_model"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

}  // namespace
}  // namespace marionette
