// marionette compare, run as a user would, with tiny step counts.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "environment_skip.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

using test::make_temp_dir;
using test::marionette_exe;
using test::run_command;

const char* const kTiny = " --steps 20 --warmup 5 --hold 5 --trials 2 --deltas 1e-4,1e-2";

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::ifstream f(path);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(f, line)) {
    std::vector<std::string> cells;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
      if (c == '"') {
        quoted = !quoted;
      } else if (c == ',' && !quoted) {
        cells.push_back(cell);
        cell.clear();
      } else {
        cell += c;
      }
    }
    cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

std::string read_file(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// A small tree (two arms on a base), where fabrik does not apply.
std::string write_tree_model(const std::string& dir) {
  const std::string path = dir + "/fork.model";
  std::ofstream(path) << "marionette-model 1\n"
                         "name Fork\n"
                         "joint base fixed\n"
                         "  center 0 0 0\n"
                         "  sphere center 0 0 0 radius 0.05\n"
                         "joint left revolute\n"
                         "  parent base\n"
                         "  center -0.1 0 0.1\n"
                         "  axis 0 1 0\n"
                         "  capsule from 0 0 0 to 0 0 0.4 radius 0.03\n"
                         "joint right revolute\n"
                         "  parent base\n"
                         "  center 0.1 0 0.1\n"
                         "  axis 1 0 0\n"
                         "  capsule from 0 0 0 to 0 0 0.4 radius 0.03\n";
  return path;
}

TEST(CompareCommand, WritesCsvAndPngForEveryRun) {
  const std::string dir = make_temp_dir("compare");
  const auto r =
      run_command(marionette_exe() + " compare --models arm2,chain10 --out-dir " + dir + kTiny);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = read_csv(dir + "/compare.csv");
  ASSERT_FALSE(rows.empty());
  const std::vector<std::string>& header = rows[0];
  ASSERT_EQ(header.size(), 16u);
  EXPECT_EQ(header[0], "model");
  EXPECT_EQ(header[3], "solver");
  EXPECT_EQ(header[7], "track_mean_error_m");
  EXPECT_EQ(header[15], "note");
  // per model: 6 solvers, dls without its guard, and 2 deltas x guard on / off
  ASSERT_EQ(rows.size(), 1u + 2u * (6u + 1u + 4u));
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& row = rows[i];
    ASSERT_EQ(row.size(), header.size()) << i;
    // a serial chain: every method applies, so every number is there and sane
    EXPECT_EQ(row[15], "") << row[0] << " " << row[3];
    const double mean = std::atof(row[7].c_str()), max = std::atof(row[8].c_str());
    const double jitter = std::atof(row[9].c_str()), time_us = std::atof(row[14].c_str());
    EXPECT_TRUE(std::isfinite(mean) && mean >= 0.0) << row[7];
    EXPECT_GE(max, mean) << row[0] << " " << row[3];
    EXPECT_TRUE(std::isfinite(jitter) && jitter >= 0.0) << row[9];
    EXPECT_GE(time_us, 0.0);
    EXPECT_LE(std::atoi(row[11].c_str()), std::atoi(row[12].c_str()));
    EXPECT_EQ(row[12], "2");
    if (row[3] == "dls")
      EXPECT_TRUE(row[5] == "on" || row[5] == "off") << row[5];
    else
      EXPECT_EQ(row[5], "");
  }
  // the summary names both models and every solver
  for (const char* s : {"arm2", "chain10", "transpose", "pinv", "sdls", "ccd", "fabrik"})
    EXPECT_NE(r.out.find(s), std::string::npos) << s;
  // the PNG (unless built without stb, which compare says): its signature, and more than a
  // blank image's worth of bytes
  if (r.err.find("built without stb_image_write") != std::string::npos) MARIONETTE_SKIP() << r.err;
  EXPECT_EQ(r.err, "");
  const std::string png = read_file(dir + "/compare.png");
  ASSERT_GT(png.size(), 8u) << r.err;
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_GT(png.size(), 20000u);
}

TEST(CompareCommand, NotesMethodsThatDoNotApply) {
  const std::string dir = make_temp_dir("compare_tree");
  const std::string model = write_tree_model(dir);
  const auto r = run_command(marionette_exe() + " compare --models " + model +
                             " --solvers fabrik,ccd --out-dir " + dir + kTiny);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = read_csv(dir + "/compare.csv");
  ASSERT_EQ(rows.size(), 3u);  // header, fabrik, ccd (no dls: no sweep)
  EXPECT_EQ(rows[1][3], "fabrik");
  EXPECT_EQ(rows[1][7], "");
  EXPECT_NE(rows[1][15].find("not applicable: fabrik: joint 'base' has 2 children"),
            std::string::npos)
      << rows[1][15];
  EXPECT_EQ(rows[2][3], "ccd");
  EXPECT_EQ(rows[2][4], "main");
  EXPECT_EQ(rows[2][2], "2");  // both arms' tips pinned
  EXPECT_NE(rows[2][7], "");
}

TEST(CompareCommand, BadInputExitsTwoWithOneLine) {
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"--solvers dls,newton",
       "marionette compare: --solvers: unknown solver 'newton' (solvers: dls, transpose, pinv, "
       "sdls, ccd, fabrik)\n"},
      {"--steps 0",
       "marionette compare: --steps: expected a whole number from 1 to 100000, got '0'\n"},
      // every count has an upper bound (issue 17, item 16)
      {"--steps 1000000000",
       "marionette compare: --steps: expected a whole number from 1 to 100000, got "
       "'1000000000'\n"},
      {"--hold 100001",
       "marionette compare: --hold: expected a whole number from 1 to 100000, got '100001'\n"},
      {"--trials 1001",
       "marionette compare: --trials: expected a whole number from 0 to 1000, got '1001'\n"},
      // every number within +-1e9 (item 3)
      {"--deltas 1e-3,1e308",
       "marionette compare: --deltas: expected a positive number, got '1e308' (numbers are "
       "within +-1e9)\n"},
      {"--deltas 1e-3,-1", "marionette compare: --deltas: every factor must be positive\n"},
      {"--models /nonexistent/x.model",
       "marionette compare: /nonexistent/x.model: cannot open (No such file or directory)\n"},
  };
  for (const Case& c : cases) {
    const auto r = run_command(marionette_exe() + " compare " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_EQ(r.err, c.message) << c.args;
    EXPECT_EQ(r.out, "") << c.args;
  }
}

TEST(CompareCommand, HelpListsTheProtocolOptions) {
  const auto r = run_command(marionette_exe() + " compare --help");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* o : {"--models", "--solvers", "--out-dir", "--warmup", "--steps", "--hold",
                        "--trials", "--deltas"})
    EXPECT_NE(r.out.find(o), std::string::npos) << o;
}

}  // namespace
}  // namespace marionette
