// marionette fk, run as a user would: the executable, its stdout, stderr and exit status.
#include <gtest/gtest.h>

#include <cmath>

#include "json.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

using test::marionette_exe;
using test::run_command;

TEST(FkCommand, JsonForArm2AtAPose) {
  // q = (90deg, -90deg): upper arm up, forearm back along +x (see forward_kinematics_test)
  const auto r = run_command(marionette_exe() + " fk --model " + test::models_dir() +
                             "/arm2.model --q 1.5707963267948966,-1.5707963267948966 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto doc = test::parse_json(r.out);
  ASSERT_TRUE(doc.has_value()) << r.out;
  const auto& j = *doc;
  EXPECT_EQ(j.at("dof").get<double>(), 2);
  ASSERT_EQ(j.at("joints").size(), 3u);
  EXPECT_EQ(j.at("joints").at(0).at("name").get<std::string>(), "base");
  EXPECT_TRUE(j.at("joints").at(0).at("parent").is_null());
  EXPECT_EQ(j.at("joints").at(2).at("parent").get<std::string>(), "shoulder");
  EXPECT_EQ(j.at("joints").at(2).at("type").get<std::string>(), "revolute");
  EXPECT_EQ(j.at("joints").at(2).at("link").get<std::string>(), "forearm");
  EXPECT_EQ(j.at("joints").at(2).at("dof").get<double>(), 1);
  const auto axis = j.at("joints").at(2).at("axis").get<std::vector<double>>();
  EXPECT_NEAR(axis[1], -1.0, 1e-15);
  const auto world = j.at("joints")
                         .at(2)
                         .at("world")
                         .get<std::vector<double>>();  // column-major, translation last
  ASSERT_EQ(world.size(), 16u);
  EXPECT_NEAR(world[12], 0.0, 1e-12);
  EXPECT_NEAR(world[14], 1.8, 1e-12);
  EXPECT_EQ(world[15], 1.0);
  ASSERT_EQ(j.at("links").size(), 3u);
  EXPECT_EQ(j.at("links").at(1).at("name").get<std::string>(), "upper_arm");
  EXPECT_EQ(j.at("com").get<std::vector<double>>().size(), 3u);
}

TEST(FkCommand, BundledNameAndDefaultRestPose) {
  const auto r = run_command(marionette_exe() + " fk --model chain10 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = test::parse_json(r.out);
  ASSERT_TRUE(doc.has_value());
  EXPECT_EQ(doc->at("dof").get<double>(), 10);
  const auto world = doc->at("joints").at(10).at("world").get<std::vector<double>>();
  EXPECT_NEAR(world[14], 1.9, 1e-12);  // j10 sits 0.1 + 9 * 0.2 m up at rest
}

TEST(FkCommand, TableWithoutJson) {
  const auto r = run_command(marionette_exe() + " fk --model arm2");
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("Two-link planar arm: 3 joints, 2 DOF"), std::string::npos) << r.out;
}

TEST(FkCommand, BadInputExitsTwoWithOneLine) {
  struct Case {
    std::string args, message;
  };
  const std::string data = test::test_data_dir();
  const Case cases[] = {
      {"--model /nonexistent/m.model",
       "marionette fk: /nonexistent/m.model: cannot open (No such file or directory)\n"},
      {"--model arm2 --q 1,x", "marionette fk: --q: expected comma-separated numbers, got '1,x'\n"},
      {"--model arm2 --q 1,2,3",
       "marionette fk: --q: expected 2 numbers (the model's DOF count), got 3\n"},
      {"--model " + data + "/malformed.model",
       "marionette fk: " + data +
           "/malformed.model:7: expected 3 numbers x y z after 'axis', got 2 values\n"},
      {"--q 1",
       "marionette fk: missing required option '--model FILE' (see 'marionette fk --help')\n"},
      {"--model arm2 --frobnicate",
       "marionette fk: unknown option '--frobnicate' (see 'marionette fk --help')\n"},
      {"--model", "marionette fk: option '--model' needs a value FILE\n"},
  };
  for (const Case& c : cases) {
    const auto r = run_command(marionette_exe() + " fk " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_EQ(r.err, c.message) << c.args;
    EXPECT_EQ(r.out, "") << c.args;
  }
}

TEST(FkCommand, HelpListsEveryOption) {
  const auto r = run_command(marionette_exe() + " fk --help");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* opt : {"--model FILE", "--q a,b,...", "--json", "--help"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  const auto top = run_command(marionette_exe() + " --help");
  ASSERT_EQ(top.exit_code, 0);
  for (const char* cmd : {"fk", "solve"})
    EXPECT_NE(top.out.find(std::string("  ") + cmd), std::string::npos);
  const auto unknown = run_command(marionette_exe() + " frobnicate");
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_EQ(unknown.err, "marionette: unknown command 'frobnicate' (see 'marionette --help')\n");
}

}  // namespace
}  // namespace marionette
