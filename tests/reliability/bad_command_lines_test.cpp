// The bad command lines (bad_command_lines.hpp) through the marionette executable: each exits 2
// at once (a FIFO is not waited on, /dev/zero not read) with exactly its one line on stderr and
// nothing on stdout.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "bad_command_lines.hpp"
#include "environment_skip.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

// Time a case may take before it counts as hanging (a blocked read of a FIFO waits forever),
// seconds; loading a model and refusing takes well under one.
constexpr int kMaxSeconds = 30;

class BadCommandLines : public ::testing::TestWithParam<test::BadCommandLine> {
 protected:
  void SetUp() override {
#ifndef MARIONETTE_HAVE_HEADLESS
    if (GetParam().needs_headless) MARIONETTE_SKIP() << "built without the headless renderer";
#endif
#ifndef MARIONETTE_HAVE_WINDOW
    if (GetParam().needs_window) MARIONETTE_SKIP() << "built without the posing window";
#endif
    dir_ = test::make_temp_dir("bad-command-line");
    if (GetParam().setup) GetParam().setup(dir_);
  }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
  }
  std::string dir_;
};

TEST_P(BadCommandLines, ExitTwoAtOnceWithOneLine) {
  const test::BadCommandLine& c = GetParam();
  const auto start = std::chrono::steady_clock::now();
  // DISPLAY unset: a window command that got past its options would fail to open (exit 1)
  const test::CommandResult r =
      test::run_command("env -u DISPLAY timeout " + std::to_string(kMaxSeconds) + " " +
                        test::marionette_exe() + " " + test::expand(c.args, dir_) + " </dev/null");
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_EQ(r.err, test::expand(c.message, dir_) + "\n");
  EXPECT_LT(seconds, kMaxSeconds);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadCommandLines, ::testing::ValuesIn(test::bad_command_lines()),
                         [](const ::testing::TestParamInfo<test::BadCommandLine>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace marionette
