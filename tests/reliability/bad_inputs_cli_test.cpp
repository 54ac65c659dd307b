// The bad-input catalogue through the marionette executable: `marionette fk --model BAD` (and
// `export-bvh --clip BAD` for clips) exits 2 with exactly one line on stderr and writes nothing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "bad_inputs.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

class BadInputsCli : public ::testing::TestWithParam<test::BadInput> {
 protected:
  void SetUp() override {
    dir_ = test::make_temp_dir("bad-input-cli");
    path_ = dir_ + "/bad." + GetParam().extension;
    std::ofstream(path_, std::ios::binary) << GetParam().text();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string dir_, path_;
};

TEST_P(BadInputsCli, ExitsTwoWithOneLine) {
  const test::BadInput& c = GetParam();
  std::string command, prefix;
  const std::string out = dir_ + "/out.bvh";
  if (c.is_clip()) {
    command = test::marionette_exe() + " export-bvh --model " + test::models_dir() +
              "/arm2.model --clip " + path_ + " --out " + out;
    prefix = "marionette export-bvh: ";
  } else {
    command = test::marionette_exe() + " fk --model " + path_;
    prefix = "marionette fk: ";
  }
  const test::CommandResult r = test::run_command(command);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.out, "");
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "more than one line:\n" << r.err;
  ASSERT_EQ(r.err.compare(0, prefix.size(), prefix), 0) << r.err;
  const std::string error = r.err.substr(prefix.size(), r.err.size() - prefix.size() - 1);
  EXPECT_TRUE(test::matches(c, path_, error))
      << "expected: " << path_ << ":" << c.message << "\n     got: " << error;
  EXPECT_FALSE(std::filesystem::exists(out));
}

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInputsCli, ::testing::ValuesIn(test::bad_inputs()),
                         [](const ::testing::TestParamInfo<test::BadInput>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace marionette
