// marionette solve, run as a user would.
#include <gtest/gtest.h>

#include <cmath>

#include "json.hpp"
#include "marionette/kinematics/solvers.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

using test::marionette_exe;
using test::run_command;

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
                   (a[2] - b[2]) * (a[2] - b[2]));
}

TEST(SolveCommand, ReachableTargetConverges) {
  // the forearm tip to (0.7, 0, 1.8): q = (90deg, -90deg) is one solution
  const auto r =
      run_command(marionette_exe() + " solve --model arm2 --pin forearm:0.7,0,0=0.7,0,1.8 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = test::parse_json(r.out);
  ASSERT_TRUE(doc.has_value()) << r.out;
  const auto& j = *doc;
  EXPECT_TRUE(j.at("converged").get<bool>());
  EXPECT_LE(j.at("residual").get<double>(), 1e-9);
  EXPECT_GT(j.at("iterations").get<double>(), 0);
  EXPECT_GE(j.at("time_us").get<double>(), 0);
  EXPECT_EQ(j.at("q").get<std::vector<double>>().size(), 2u);
  ASSERT_EQ(j.at("pins").size(), 1u);
  EXPECT_EQ(j.at("pins").at(0).at("link").get<std::string>(), "forearm");
  EXPECT_LE(distance(j.at("pins").at(0).at("target").get<std::vector<double>>(),
                     j.at("pins").at(0).at("reached").get<std::vector<double>>()),
            1e-9);
}

TEST(SolveCommand, UnreachableReportsNotConvergedWithExitZero) {
  const auto r = run_command(
      marionette_exe() + " solve --model arm2 --pin forearm:0.7,0,0=3,0,1 --damping 0.01 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = test::parse_json(r.out);
  ASSERT_TRUE(doc.has_value());
  EXPECT_FALSE(doc->at("converged").get<bool>());
  EXPECT_NEAR(doc->at("residual").get<double>(), 1.5, 1e-5);
}

TEST(SolveCommand, OptionsAreHonoured) {
  // chain10, two pins, custom weights, start pose and COM: checks every option parses and runs
  const auto r = run_command(marionette_exe() +
                             " solve --model chain10 --pin link10:0,0,0.2=0.5,0,1.5 "
                             "--pin link5:0,0,0=0.1,0,0.8 --weights 5,1,1,1,1,1,1,1,1,1 "
                             "--q0 0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1 --iterations 2000 "
                             "--tol 1e-10 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = test::parse_json(r.out);
  ASSERT_TRUE(doc.has_value());
  EXPECT_TRUE(doc->at("converged").get<bool>());
  EXPECT_LE(doc->at("residual").get<double>(), 1e-10);
  EXPECT_EQ(doc->at("pins").size(), 2u);
  // --iterations 1 stops after one step
  const auto one =
      run_command(marionette_exe() +
                  " solve --model chain10 --pin link10:0,0,0.2=0.5,0,1.5 --iterations 1 --json");
  const auto d1 = test::parse_json(one.out);
  ASSERT_TRUE(d1.has_value());
  EXPECT_EQ(d1->at("iterations").get<double>(), 1);
  EXPECT_FALSE(d1->at("converged").get<bool>());
}

TEST(SolveCommand, BadInputExitsTwoWithOneLine) {
  struct Case {
    std::string args, message;
  };
  const std::string p = " --pin forearm:0.7,0,0=0.7,0,1.8";
  const Case cases[] = {
      {"--model /nonexistent/m.model" + p,
       "marionette solve: /nonexistent/m.model: cannot open (No such file or directory)\n"},
      {"--model arm2 --pin hand:0,0,0=1,1,1",
       "marionette solve: --pin: unknown link 'hand' (links: base, upper_arm, forearm)\n"},
      {"--model arm2 --pin forearm:0,0=1,1,1",
       "marionette solve: --pin: expected 3 numbers lx,ly,lz after 'LINK:', got '0,0'\n"},
      {"--model arm2 --pin forearm:0,0,0=1,1,abc",
       "marionette solve: --pin: expected 3 numbers wx,wy,wz after '=', got '1,1,abc'\n"},
      {"--model arm2 --pin forearm",
       "marionette solve: --pin: expected LINK:lx,ly,lz=wx,wy,wz, got 'forearm'\n"},
      {"--model arm2" + p + " --damping -1",
       "marionette solve: --damping: expected a positive number, got '-1'\n"},
      {"--model arm2" + p + " --damping 1e-3x",
       "marionette solve: --damping: expected a positive number, got '1e-3x'\n"},
      {"--model arm2" + p + " --weights 1",
       "marionette solve: --weights: expected 2 numbers (one per DOF), got 1\n"},
      {"--model arm2" + p + " --iterations 0",
       "marionette solve: --iterations: expected a whole number from 1 to 1000000, got '0'\n"},
      {"--model arm2" + p + " --com-xy 1",
       "marionette solve: --com-xy: expected 2 numbers (x,y), got 1\n"},
      {"--model arm2",
       "marionette solve: nothing to solve: give --pin, --hold, --orient, --hold-orient or "
       "--com-xy\n"},
      {"--model arm2 --orient forearm",
       "marionette solve: --orient: expected LINK=rx,ry,rz, got 'forearm'\n"},
      {"--model arm2 --orient hand=0,0,0", "marionette solve: --orient: unknown link 'hand'\n"},
      {"--model arm2" + p + " --rest-pull 2",
       "marionette solve: --rest-pull: expected a number in [0, 1], got '2'\n"},
      {"--model arm2" + p + " --budget-ms -1",
       "marionette solve: --budget-ms: expected milliseconds from 0 to 60000, got '-1'\n"},
      {"--model " + test::test_data_dir() + "/malformed.model" + p,
       "marionette solve: " + test::test_data_dir() +
           "/malformed.model:7: expected 3 numbers x y z after 'axis', got 2 values\n"},
  };
  for (const Case& c : cases) {
    const auto r = run_command(marionette_exe() + " solve " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_EQ(r.err, c.message) << c.args;
  }
}

TEST(SolveCommand, OrientationRestPullAndRestarts) {
  // the forearm pointing straight up: rotation vector (0, -pi/2, 0) turns +x (the forearm's rest
  // direction) to +z; with the tip pinned 1.5 m above the shoulder this is the straight arm
  const auto r =
      run_command(marionette_exe() +
                  " solve --model arm2 --pin forearm:0.7,0,0=0,0,2.5 "
                  "--orient forearm=0,-1.5707963267948966,0 --rest-pull 0.1 --budget-ms 2 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = test::parse_json(r.out);
  ASSERT_TRUE(doc.has_value()) << r.out;
  EXPECT_TRUE(doc->at("converged").get<bool>());
  EXPECT_GE(doc->at("attempts").get<double>(), 1);
  const auto q = doc->at("q").get<std::vector<double>>();
  EXPECT_NEAR(q[0], 1.5707963267948966, 1e-6);
  EXPECT_NEAR(q[1], 0.0, 1e-6);
  // a target out of reach: restarts are tried within the budget and counted
  const auto far = run_command(
      marionette_exe() + " solve --model arm2 --pin forearm:0.7,0,0=5,0,1 --budget-ms 3 --json");
  const auto d2 = test::parse_json(far.out);
  ASSERT_TRUE(d2.has_value()) << far.out;
  EXPECT_FALSE(d2->at("converged").get<bool>());
  EXPECT_GT(d2->at("attempts").get<double>(), 1);
  const auto none = run_command(
      marionette_exe() + " solve --model arm2 --pin forearm:0.7,0,0=5,0,1 --restarts 0 --json");
  const auto d3 = test::parse_json(none.out);
  ASSERT_TRUE(d3.has_value()) << none.out;
  EXPECT_EQ(d3->at("attempts").get<double>(), 1);
}

TEST(SolveCommand, TheDefaultAnswerDoesNotDependOnTheClock) {
  // no wall-clock budget by default: a fixed number of seeded restarts, the same q every time
  const std::string cmd =
      marionette_exe() + " solve --model chain10 --pin link10:0,0,0.2=0.5,0,4 --json";
  const auto a = run_command(cmd), b = run_command(cmd);
  const auto da = test::parse_json(a.out), db = test::parse_json(b.out);
  ASSERT_TRUE(da.has_value() && db.has_value()) << a.out << b.err;
  EXPECT_EQ(da->at("attempts").get<double>(), 1 + kDefaultMaxRestarts);
  EXPECT_EQ(da->at("q").get<std::vector<double>>(), db->at("q").get<std::vector<double>>());
  const auto help = run_command(marionette_exe() + " solve --help");
  EXPECT_NE(help.out.find("the same answer on every machine"), std::string::npos) << help.out;
}

TEST(SolveCommand, HeldPinsStayWhileAPulledOneIsOutOfReach) {
  // the case: the humanoid's feet held where they stand, the left hand pulled 3 m above
  // its reach; the feet used to be pulled 0.59 m off their pins
  const auto r =
      run_command(marionette_exe() +
                  " solve --model humanoid --hold left_foot:0,-0.07,-0.075=0.095,-0.065,0"
                  " --hold right_foot:0,-0.07,-0.075=-0.095,-0.065,0"
                  " --pin left_hand:0,0,-0.1=0.24,0,5 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = test::parse_json(r.out);
  ASSERT_TRUE(doc.has_value()) << r.out;
  EXPECT_FALSE(doc->at("converged").get<bool>());
  const auto& pins = doc->at("pins");
  ASSERT_EQ(pins.size(), 3u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(pins[i].at("held").get<bool>());
    const auto t = pins[i].at("target").get<std::vector<double>>(),
               reached = pins[i].at("reached").get<std::vector<double>>();
    EXPECT_LE(std::hypot(t[0] - reached[0], t[1] - reached[1], t[2] - reached[2]), 1e-9) << i;
  }
  EXPECT_FALSE(pins[2].at("held").get<bool>());
  EXPECT_GT(pins[2].at("reached").get<std::vector<double>>()[2], 2.0);  // the hand is up
  // held constraints need dls
  const auto other = run_command(marionette_exe() +
                                 " solve --model chain10 --hold link10:0,0,0.2=0.3,0,1.8"
                                 " --solver transpose");
  EXPECT_EQ(other.exit_code, 2);
  EXPECT_NE(other.err.find("need dls"), std::string::npos) << other.err;
}

TEST(SolveCommand, HelpListsEveryOption) {
  const auto r = run_command(marionette_exe() + " solve --help");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* opt :
       {"--model", "--pin", "--hold", "--orient", "--hold-orient", "--com-xy", "--rest-pull",
        "--restarts", "--budget-ms", "--damping", "--weights", "--q0", "--iterations", "--tol",
        "--tip", "--base", "--batch", "--threads", "--json"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

}  // namespace
}  // namespace marionette
