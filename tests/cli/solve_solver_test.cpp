// marionette solve --solver: every method through the solve command.
#include <gtest/gtest.h>

#include <string>

#include "json.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

using test::marionette_exe;
using test::run_command;

TEST(SolveSolverOption, EveryMethodReachesAReachableTarget) {
  // chain10, the tip to (0.5, 0, 1.5) from a bent start
  for (const char* name : {"dls", "transpose", "pinv", "sdls", "ccd", "fabrik"}) {
    const auto r = run_command(marionette_exe() +
                               " solve --model chain10 --pin link10:0,0,0.2=0.5,0,1.5 --q0 "
                               "0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1,0.1 --tol 1e-6 "
                               "--iterations 20000 --json --solver " +
                               name);
    ASSERT_EQ(r.exit_code, 0) << name << ": " << r.err;
    const auto doc = test::parse_json(r.out);
    ASSERT_TRUE(doc.has_value()) << r.out;
    EXPECT_EQ(doc->at("solver").get<std::string>(), name);
    EXPECT_TRUE(doc->at("converged").get<bool>())
        << name << " residual " << doc->at("residual").get<double>();
    EXPECT_LE(doc->at("residual").get<double>(), 1e-6) << name;
  }
}

TEST(SolveSolverOption, DefaultIsDls) {
  const auto r =
      run_command(marionette_exe() + " solve --model arm2 --pin forearm:0.7,0,0=0.7,0,1.8 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = test::parse_json(r.out);
  ASSERT_TRUE(doc.has_value());
  EXPECT_EQ(doc->at("solver").get<std::string>(), "dls");
}

TEST(SolveSolverOption, RefusalsExitTwoWithOneLine) {
  struct Case {
    std::string args, message;
  };
  const std::string pin = " --model chain10 --pin link10:0,0,0.2=0.5,0,1.5";
  const Case cases[] = {
      {pin + " --solver newton",
       "marionette solve: --solver: unknown solver 'newton' (solvers: dls, transpose, pinv, sdls, "
       "ccd, fabrik)\n"},
      {pin + " --com-xy 0,0 --solver ccd",
       "marionette solve: --solver: ccd: cannot hold the centre of mass (it turns joints toward "
       "pinned points only)\n"},
      {pin + " --pin link5:0,0,0=0.2,0,0.8 --solver fabrik",
       "marionette solve: --solver: fabrik: needs exactly one pin (2 given)\n"},
      {pin + " --rest-pull 0.1 --solver pinv",
       "marionette solve: --solver pinv: --rest-pull, --restarts and --budget-ms are dls "
       "options\n"},
  };
  for (const Case& c : cases) {
    const auto r = run_command(marionette_exe() + " solve" + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_EQ(r.err, c.message) << c.args;
  }
}

TEST(SolveSolverOption, HelpNamesTheSolvers) {
  const auto r = run_command(marionette_exe() + " solve --help");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("--solver NAME"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("transpose, pinv, sdls, ccd or fabrik"), std::string::npos);
}

}  // namespace
}  // namespace marionette
