// The chain ik-protocol and solve work on (src/cli/chain.hpp), on the usual ROS UR5 description
// (tests/data/urdf/ur5.urdf: its last link in file order is `base`, fixed under base_link): by
// default the tip of the chain with the most DOF, --base LINK --tip LINK as TRAC-IK's
// chain_start and chain_end with every other DOF held still, a tip no DOF moves refused.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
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

// ik-protocol's sample count and time budget here: few samples (a Debug build on a loaded
// machine), a budget generous enough that the rate does not depend on the load.
const std::string kProtocol = " --samples 40 --budget-ms 100 --json";
// The share of samples that must be solved (TRAC-IK's protocol on a UR5 solves all of them).
constexpr double kMinSuccessPercent = 95.0;

TEST(IkProtocolChain, DefaultTipIsTheDeepestLinkNotTheLastInFileOrder) {
  // before: the last link, `base`, which no DOF moves: "100.00% solved, median 0 us"
  const auto r = run_command(marionette_exe() + " ik-protocol --model " + ur5() + kProtocol);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = test::parse_json(r.out);
  ASSERT_TRUE(doc.has_value()) << r.out;
  EXPECT_EQ(doc->at("base").get<std::string>(), "world");
  // ee_link and tool0 both end the 6-DOF chain; ee_link comes first in file order
  EXPECT_EQ(doc->at("tip").get<std::string>(), "ee_link");
  EXPECT_EQ(doc->at("chain_dof").get<int>(), 6);
  EXPECT_GE(doc->at("success_percent").get<double>(), kMinSuccessPercent);
  // a solve that does something takes time and at least one attempt
  EXPECT_GT(doc->at("median_us").get<double>(), 0.0);
  EXPECT_GE(doc->at("mean_attempts").get<double>(), 1.0);
}

TEST(IkProtocolChain, BaseAndTipPickASubChain) {
  // shoulder_link's own joint (shoulder_pan) is outside the chain: five DOF, the pan held
  const auto r = run_command(marionette_exe() + " ik-protocol --model " + ur5() +
                             " --base shoulder_link --tip tool0" + kProtocol);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = test::parse_json(r.out);
  ASSERT_TRUE(doc.has_value()) << r.out;
  EXPECT_EQ(doc->at("base").get<std::string>(), "shoulder_link");
  EXPECT_EQ(doc->at("tip").get<std::string>(), "tool0");
  EXPECT_EQ(doc->at("chain_dof").get<int>(), 5);
  EXPECT_EQ(doc->at("dof").get<int>(), 6);
  EXPECT_GE(doc->at("success_percent").get<double>(), kMinSuccessPercent);
}

TEST(IkProtocolChain, TextNamesTheChain) {
  const auto r = run_command(marionette_exe() + " ik-protocol --model " + ur5() +
                             " --samples 5 --budget-ms 100");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("ur5 (6 DOF from 'world' to 'ee_link'): ", 0), 0u) << r.out;
}

// tool0's world position at q = (0.3, -0.8, 1.0, -0.5, 0.7, 0.2), from `marionette fk`.
std::vector<double> tool0_at_goal() {
  const auto r = run_command(marionette_exe() + " fk --model " + ur5() +
                             " --q 0.3,-0.8,1.0,-0.5,0.7,0.2 --json");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto doc = test::parse_json(r.out);
  if (!doc) return {};
  for (const auto& joint : doc->at("joints"))
    if (joint.at("link").get<std::string>() == "tool0") {
      const auto world = joint.at("world").get<std::vector<double>>();  // column-major 4 x 4
      return {world[12], world[13], world[14]};
    }
  return {};
}

std::string pin_tool0(const std::vector<double>& p) {
  return " --pin tool0:0,0,0=" + std::to_string(p[0]) + "," + std::to_string(p[1]) + "," +
         std::to_string(p[2]);
}

// The start: the pan already at the goal's 0.3, the rest bent (the rest pose is singular).
const std::string kStart = " --q0 0.3,-0.5,0.5,-0.3,0.4,0.1";

TEST(SolveChain, DofOutsideTheChainStayWhereTheyStart) {
  const std::vector<double> goal = tool0_at_goal();
  ASSERT_EQ(goal.size(), 3u);
  for (const std::string solver : {"dls", "pinv", "sdls", "ccd"}) {
    SCOPED_TRACE(solver);
    const auto r = run_command(marionette_exe() + " solve --model " + ur5() + pin_tool0(goal) +
                               kStart + " --base shoulder_link --tip tool0 --solver " + solver +
                               " --iterations 20000 --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto doc = test::parse_json(r.out);
    ASSERT_TRUE(doc.has_value()) << r.out;
    EXPECT_TRUE(doc->at("converged").get<bool>());
    EXPECT_LE(doc->at("residual").get<double>(), 1e-5);
    EXPECT_EQ(doc->at("q").at(0).get<double>(), 0.3);  // shoulder_pan, held
  }
}

TEST(SolveChain, WithoutBaseAndTipEveryDofMoves) {
  // the control: the same solve moves the pan when nothing is held
  const std::vector<double> goal = tool0_at_goal();
  ASSERT_EQ(goal.size(), 3u);
  const auto r = run_command(marionette_exe() + " solve --model " + ur5() + pin_tool0(goal) +
                             kStart + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = test::parse_json(r.out);
  ASSERT_TRUE(doc.has_value()) << r.out;
  EXPECT_TRUE(doc->at("converged").get<bool>());
  EXPECT_NE(doc->at("q").at(0).get<double>(), 0.3);
}

TEST(SolveChain, TipAloneRunsFromTheRoot) {
  // --tip wrist_2_link: wrist_3 is outside the chain and stays
  const auto r = run_command(marionette_exe() + " solve --model " + ur5() +
                             " --pin wrist_2_link:0,0,0=0.4,0.2,0.4 --q0 0.1,-0.5,0.5,-0.3,0.4,0.7 "
                             "--tip wrist_2_link --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = test::parse_json(r.out);
  ASSERT_TRUE(doc.has_value()) << r.out;
  EXPECT_TRUE(doc->at("converged").get<bool>());
  EXPECT_EQ(doc->at("q").at(5).get<double>(), 0.7);
}

TEST(IkProtocolChain, HelpNamesBaseAndTip) {
  const auto r = run_command(marionette_exe() + " ik-protocol --help");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* opt : {"--base LINK", "--tip LINK", "chain_start", "held"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

// The CLI half of "the residual is always the true distance" (the solver's half is issue 18's):
// on a model no DOF moves, solve prints the pin's real distance, sqrt(75) = 8.66 m, and that it
// did not converge (it printed "converged after 1 iterations, residual 0 m").
TEST(SolveZeroDof, PrintsTheTrueDistance) {
  const std::string dir = test::make_temp_dir("solve-zero-dof");
  std::ofstream(dir + "/still.model")
      << "marionette-model 1\nname Still\njoint a fixed\n  center 0 0 0\n";
  const auto r = run_command(marionette_exe() + " solve --model " + dir +
                             "/still.model --pin a:0,0,0=5,5,5 --json");
  std::filesystem::remove_all(dir);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = test::parse_json(r.out);
  ASSERT_TRUE(doc.has_value()) << r.out;
  EXPECT_FALSE(doc->at("converged").get<bool>());
  EXPECT_NEAR(doc->at("residual").get<double>(), std::sqrt(75.0), 1e-9);
}

}  // namespace
}  // namespace marionette
