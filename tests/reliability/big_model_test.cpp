// Whatever a loader accepts, every command handles or refuses in one line (issue 17, item 15): a
// chain of 100000 revolute joints, the most a .model may hold, through fk, export-bvh, render,
// record, and the commands that cannot cope with it (compare, damping-study, solve with ccd or
// fabrik), which must say so instead of running for hours or aborting.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "environment_skip.hpp"
#include "json.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

constexpr int kJoints = 100000;  // the .model loader's limit

class HundredThousandJoints : public ::testing::Test {
 protected:
  // the chain and a clip of it, written once for all the tests here
  static void SetUpTestSuite() {
    dir_ = new std::string(test::make_temp_dir("big-model"));
    std::ofstream model(*dir_ + "/chain.model");
    model << "marionette-model 1\nname Long chain\n";
    for (int i = 0; i < kJoints; ++i) {
      model << "joint j" << i << " revolute\n";
      if (i > 0) model << "  parent j" << i - 1 << "\n";
      // centres in world coordinates: a millimetre apart along x
      model << "  center " << i / 1000 << "." << std::setw(3) << std::setfill('0') << i % 1000
            << " 0 0\n  axis 0 " << (i % 2) << " " << (1 - i % 2)
            << "\n  capsule from 0 0 0 to 0.001 0 0 radius 0.0002\n";
    }
    std::ofstream clip(*dir_ + "/chain.clip");
    clip << "marionette-clip 1\nmodel Long chain\ndofs";
    for (int i = 0; i < kJoints; ++i) clip << " j" << i;
    clip << "\nkey 0";
    for (int i = 0; i < kJoints; ++i) clip << " 0.00001";
    clip << "\n";
  }
  static void TearDownTestSuite() {
    std::filesystem::remove_all(*dir_);
    delete dir_;
  }
  static std::string model() { return *dir_ + "/chain.model"; }
  static std::string run(const std::string& args) {
    return test::marionette_exe() + " " + args + " </dev/null";
  }
  // one line on stderr, exit 2, naming the limit
  static void expect_refused(const std::string& args, const std::string& message) {
    const test::CommandResult r = test::run_command(run(args));
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.err, message + "\n");
    EXPECT_EQ(r.out, "");
  }
  static std::string* dir_;
};
std::string* HundredThousandJoints::dir_ = nullptr;

TEST_F(HundredThousandJoints, FkPrintsEveryJointAsJson) {
  const test::CommandResult r = test::run_command(run("fk --model " + model() + " --json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::optional<test::Json> doc = test::parse_json(r.out);
  ASSERT_TRUE(doc);
  EXPECT_EQ(doc->at("dof").get<int>(), kJoints);
  EXPECT_EQ(doc->at("joints").size(), static_cast<std::size_t>(kJoints));
  // the tip is 99.999 m along x at rest
  EXPECT_NEAR(doc->at("joints").at(kJoints - 1).at("world").at(12).get<double>(), 99.999, 1e-6);
}

TEST_F(HundredThousandJoints, ExportBvhWritesALinearFile) {
  const std::string out = *dir_ + "/chain.bvh";
  const test::CommandResult r = test::run_command(
      run("export-bvh --model " + model() + " --clip " + *dir_ + "/chain.clip --out " + out));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("wrote " + out + ": 100000 joints, 1 frame", 0), 0u) << r.out;
  EXPECT_LT(std::filesystem::file_size(out), 400u * kJoints);
}

TEST_F(HundredThousandJoints, RenderAndRecordDrawIt) {
#ifndef MARIONETTE_HAVE_HEADLESS
  MARIONETTE_SKIP() << "built without the headless renderer";
#endif
  const std::string png = *dir_ + "/chain.png";
  const test::CommandResult r =
      test::run_command(run("render --model " + model() + " --size 160x120 --out " + png));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(std::filesystem::file_size(png), 0u);
  const test::CommandResult rec =
      test::run_command(run("record --model " + model() + " --clip " + *dir_ +
                            "/chain.clip --size 160x120 --frames " + *dir_ + "/frames"));
  ASSERT_EQ(rec.exit_code, 0) << rec.err;
  EXPECT_TRUE(std::filesystem::exists(*dir_ + "/frames/frame_000001.png"));
}

TEST_F(HundredThousandJoints, CommandsThatCannotCopeSaySoInOneLine) {
  expect_refused(
      "compare --models " + model(),
      "marionette compare: " + model() + ": 100000 DOF; compare takes models of at most 1000");
  expect_refused("damping-study --models " + model(),
                 "marionette damping-study: " + model() +
                     ": 100000 DOF; damping-study takes models of at most 1000");
  // ccd's sweeps cost DOF^2 an iteration (two took minutes); fabrik refuses the chain's crossed
  // axes first, either way in one line
  expect_refused(
      "solve --model " + model() + " --pin j99999:0,0,0=1,1,1 --iterations 2 --solver ccd",
      "marionette solve: --solver ccd: at most 2000 DOF (its sweeps cost DOF^2 per "
      "iteration), the model has 100000");
  const test::CommandResult fabrik = test::run_command(
      run("solve --model " + model() + " --pin j99999:0,0,0=1,1,1 --iterations 2 --solver fabrik"));
  EXPECT_EQ(fabrik.exit_code, 2) << fabrik.err;
  EXPECT_EQ(std::count(fabrik.err.begin(), fabrik.err.end(), '\n'), 1) << fabrik.err;
}

}  // namespace
}  // namespace marionette
