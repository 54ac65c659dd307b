// marionette solve --batch: one JSON answer per line in input order, the same bytes for any
// thread count, each answer the one a single `marionette solve` run gives; the problems written by
// ik-protocol --write-batch (TRAC-IK's protocol on the UR5 description).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "json.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

using test::marionette_exe;
using test::run_command;

std::string ur5() {
  return test::test_data_dir() + "/urdf/ur5.urdf";
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

class BatchSolve : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::make_temp_dir("batch-solve");
    problems_ = dir_ + "/problems.jsonl";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // `count` TRAC-IK problems on the UR5 (--base and --tip when given)
  void write_problems(int count, const std::string& chain = "") {
    const auto r =
        run_command(marionette_exe() + " ik-protocol --model " + ur5() + chain +
                    " --seed 3 --samples " + std::to_string(count) + " --write-batch " + problems_);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ASSERT_EQ(r.out, "wrote " + problems_ + ": " + std::to_string(count) + " problems\n");
  }
  std::string batch(const std::string& options) {
    const auto r = run_command(marionette_exe() + " solve --model " + ur5() + " --batch " +
                               problems_ + " --tol 1e-5 " + options);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(r.err, "");
    return r.out;
  }
  std::string dir_, problems_;
};

TEST_F(BatchSolve, SameBytesForAnyThreadCount) {
  write_problems(60);
  const std::string one = batch("--threads 1");
  EXPECT_EQ(batch("--threads 2"), one);
  EXPECT_EQ(batch("--threads 3"), one);
  EXPECT_EQ(batch(""), one);  // every core
  const std::vector<std::string> answers = lines_of(one);
  ASSERT_EQ(answers.size(), 60u);
  int converged = 0;
  for (std::size_t i = 0; i < answers.size(); ++i) {
    const auto doc = test::parse_json(answers[i]);
    ASSERT_TRUE(doc.has_value()) << answers[i];
    EXPECT_EQ(doc->at("line").get<int>(), static_cast<int>(i + 1));  // input order
    EXPECT_EQ(doc->at("q").size(), 6u);
    converged += doc->at("converged").get<bool>() ? 1 : 0;
  }
  // restarts bounded by --iterations solve the protocol's reachable poses
  EXPECT_GE(converged, 57);
}

TEST_F(BatchSolve, EachAnswerIsASingleSolveRuns) {
  // a single solve with its default restarts (a seeded count, no clock) is the same computation
  write_problems(6);
  const std::vector<std::string> answers = lines_of(batch("--threads 2"));
  std::ifstream in(problems_);
  std::string line;
  for (std::size_t i = 0; std::getline(in, line); ++i) {
    SCOPED_TRACE(line);
    const auto problem = test::parse_json(line);
    ASSERT_TRUE(problem.has_value());
    std::string args;
    for (const auto& pin : problem->at("pins")) {
      std::ostringstream p;
      p.precision(17);
      const auto point = pin.at("point").get<std::vector<double>>();
      const auto target = pin.at("target").get<std::vector<double>>();
      p << " --pin " << pin.at("link").get<std::string>() << ":" << point[0] << "," << point[1]
        << "," << point[2] << "=" << target[0] << "," << target[1] << "," << target[2];
      args += p.str();
    }
    args += " --q0 0,0,0,0,0,0";
    const auto single =
        run_command(marionette_exe() + " solve --model " + ur5() + args + " --tol 1e-5 --json");
    ASSERT_EQ(single.exit_code, 0) << single.err;
    const auto s = test::parse_json(single.out);
    const auto b = test::parse_json(answers.at(i));
    ASSERT_TRUE(s.has_value() && b.has_value());
    EXPECT_EQ(b->at("q"), s->at("q"));
    for (const char* key : {"converged", "iterations", "residual", "attempts"})
      EXPECT_EQ(b->at(key), s->at(key)) << key;
  }
}

TEST_F(BatchSolve, HeldDofAndEveryConstraintKind) {
  // line 1: hold the pan by name; line 2: --base/--tip as keys; line 3: orientation, weights and
  // the COM (blank lines are skipped, the line numbers are the file's)
  std::ofstream(problems_)
      << R"({"pins": [{"link": "tool0", "target": [0.4, 0.2, 0.4]}], "hold": ["shoulder_pan_joint"], "q0": [0.3, -0.5, 0.5, -0.3, 0.4, 0.1]})"
      << "\n\n"
      << R"({"pins": [{"link": "wrist_2_link", "target": [0.4, 0.2, 0.4]}], "tip": "wrist_2_link", "q0": [0.1, -0.5, 0.5, -0.3, 0.4, 0.7]})"
      << "\n"
      << R"({"pins": [{"link": "tool0", "point": [0, 0, 0.05], "target": [0.3, 0.3, 0.3], "weight": 2}], "orientations": [{"link": "tool0", "rotation": [3.14159, 0, 0], "weight": 0.5}], "com_xy": [0.05, 0.05], "q0": [0.1, -0.5, 0.5, -0.3, 0.4, 0.1]})"
      << "\n";
  const std::vector<std::string> answers = lines_of(batch("--iterations 3000"));
  ASSERT_EQ(answers.size(), 3u);
  const auto a = test::parse_json(answers[0]), b = test::parse_json(answers[1]),
             c = test::parse_json(answers[2]);
  ASSERT_TRUE(a && b && c);
  EXPECT_EQ(a->at("line").get<int>(), 1);
  EXPECT_TRUE(a->at("converged").get<bool>());
  EXPECT_EQ(a->at("q").at(0).get<double>(), 0.3);
  EXPECT_EQ(b->at("line").get<int>(), 3);
  EXPECT_TRUE(b->at("converged").get<bool>());
  EXPECT_EQ(b->at("q").at(5).get<double>(), 0.7);
  EXPECT_EQ(c->at("line").get<int>(), 4);
  EXPECT_GE(c->at("residual").get<double>(), 0.0);  // conflicting goals: finite, not null
}

TEST_F(BatchSolve, AFullOutputIsAFailureToWrite) {
  write_problems(3);
  const auto r = run_command(marionette_exe() + " solve --model " + ur5() + " --batch " +
                             problems_ + " >/dev/full");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "marionette solve: cannot write the answers to the standard output\n");
}

TEST_F(BatchSolve, ThreadsNeedsBatch) {
  const auto r = run_command(marionette_exe() + " solve --model arm2 --pin forearm:0,0,0=1,0,1 " +
                             "--threads 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "marionette solve: --threads needs --batch\n");
}

}  // namespace
}  // namespace marionette
