// Saving never loses work: every writer that exists (save_model_file, save_clip_file,
// save_bvh_file, `marionette export-bvh --out`, and the PNG frame of `marionette render --out`)
// goes through write_file_atomic (a temporary beside the file, then a rename), so a full disk or an
// unwritable path gives one line and leaves the old file whole, with no temporary behind. (The
// videos of `marionette record` and `marionette demo` are written by ffmpeg under a temporary name
// and renamed the same way; tests/headless/record_command_test.cpp checks them.)
//
// A full disk is simulated with the file size limit (RLIMIT_FSIZE: write() fails with EFBIG once
// the temporary reaches the limit; SIGXFSZ ignored so write() returns the error), which works for
// root too, unlike a read-only directory; an unwritable path is one through a regular file, into a
// missing directory, or onto a directory.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>

#include "marionette/formats/bvh.hpp"
#include "marionette/formats/clip_file.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/formats/model_file.hpp"
#include "marionette/kinematics/pose.hpp"
#include "run_command.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

// The file size limit that stands for a full disk, bytes (every new content here is larger).
constexpr rlim_t kFullDiskBytes = 100;
// The shell's `ulimit -f` for the same, in its 512-byte blocks.
constexpr int kFullDiskBlocks = 1;

std::string slurp(const std::string& path) {
  const Result<std::string> text = read_file(path);
  return text ? *text : "(unreadable: " + text.error() + ")";
}

std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// Runs `save` with the file size limit lowered to stand for a full disk.
Result<void> with_full_disk(const std::function<Result<void>()>& save) {
  struct rlimit saved;
  if (getrlimit(RLIMIT_FSIZE, &saved) != 0) return make_error("getrlimit failed");
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = saved;
  small.rlim_cur = kFullDiskBytes;
  setrlimit(RLIMIT_FSIZE, &small);
  Result<void> r = save();
  setrlimit(RLIMIT_FSIZE, &saved);
  std::signal(SIGXFSZ, old_handler);
  return r;
}

// A clip for arm2 with enough keys to be well over the limits above.
Clip arm_clip(int keys = 40) {
  Clip clip = make_clip(test::load_bundled("arm2.model").skeleton);
  for (int i = 0; i < keys; ++i) set_key(clip, 0.1 * i, {0.01 * i, -0.02 * i});
  return clip;
}

// One writer, as a function of the path it writes.
struct Writer {
  std::string name;
  std::function<Result<void>(const std::string& path)> save;
};

std::vector<Writer> writers() {
  return {
      {"save_model_file",
       [](const std::string& path) {
         return save_model_file(test::load_bundled("humanoid.model"), path);
       }},
      {"save_clip_file", [](const std::string& path) { return save_clip_file(arm_clip(), path); }},
      {"save_bvh_file",
       [](const std::string& path) {
         return save_bvh_file(test::load_bundled("arm2.model").skeleton, arm_clip(), path);
       }},
  };
}

void PrintTo(const Writer& w, std::ostream* out) {
  *out << w.name;
}

class Saving : public ::testing::TestWithParam<Writer> {
 protected:
  void SetUp() override {
    dir_ = test::make_temp_dir("saving");
    path_ = dir_ + "/work.file";
    ASSERT_TRUE(write_file_atomic(path_, "the old work, which must survive\n").ok());
    old_ = slurp(path_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // the old file whole, and nothing else in its directory
  void expect_old_file_kept() {
    EXPECT_EQ(slurp(path_), old_);
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{"work.file"});
  }

  std::string dir_, path_, old_;
};

TEST_P(Saving, WritesAndReplaces) {
  ASSERT_TRUE(GetParam().save(path_).ok());
  EXPECT_NE(slurp(path_), old_);
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"work.file"});
  EXPECT_EQ(std::filesystem::status(path_).permissions() & std::filesystem::perms::all,
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write |
                std::filesystem::perms::group_read | std::filesystem::perms::others_read);
}

TEST_P(Saving, AFullDiskKeepsTheOldFile) {
  const Result<void> r = with_full_disk([&] { return GetParam().save(path_); });
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), path_ + ": write failed (File too large)");
  expect_old_file_kept();
}

TEST_P(Saving, APathThroughAFileIsRefused) {
  const std::string bad = path_ + "/child";
  const Result<void> r = GetParam().save(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), bad + ": cannot write (Not a directory)");
  expect_old_file_kept();
}

TEST_P(Saving, AMissingDirectoryIsRefused) {
  const std::string bad = dir_ + "/missing/work.file";
  const Result<void> r = GetParam().save(bad);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), bad + ": cannot write (No such file or directory)");
  expect_old_file_kept();
}

TEST_P(Saving, ADirectoryIsNotReplaced) {
  const std::string sub = dir_ + "/folder";
  std::filesystem::create_directory(sub);
  const Result<void> r = GetParam().save(sub);
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error(), sub + ": cannot replace (Is a directory)");
  EXPECT_TRUE(std::filesystem::is_directory(sub));
  std::filesystem::remove(sub);
  expect_old_file_kept();
}

INSTANTIATE_TEST_SUITE_P(Writers, Saving, ::testing::ValuesIn(writers()),
                         [](const ::testing::TestParamInfo<Writer>& info) {
                           return info.param.name;
                         });

// ---- the commands that write files, run as a user would

// A command line that writes OUT; its inputs live outside the output's directory.
struct CommandWriter {
  std::string name;
  std::string (*command)(const std::string& inputs, const std::string& out);
  int exit_on_failure;  // the command's documented status when it cannot write
  std::string prefix;   // of its error line
  bool needs_headless;
};

std::vector<CommandWriter> command_writers() {
  return {
      {"export_bvh",
       [](const std::string& inputs, const std::string& out) {
         return test::marionette_exe() + " export-bvh --model " + test::models_dir() +
                "/arm2.model --clip " + inputs + "/arm.clip --out " + out;
       },
       2, "marionette export-bvh: ", false},
      {"render_png",
       [](const std::string&, const std::string& out) {
         return test::marionette_exe() + " render --model " + test::models_dir() +
                "/arm2.model --size 320x240 --out " + out;
       },
       1, "marionette render: ", true},
  };
}

void PrintTo(const CommandWriter& w, std::ostream* out) {
  *out << w.name;
}

class SavingCommands : public ::testing::TestWithParam<CommandWriter> {
 protected:
  void SetUp() override {
#ifndef MARIONETTE_HAVE_HEADLESS
    if (GetParam().needs_headless) GTEST_SKIP() << "built without the headless renderer";
#endif
    inputs_ = test::make_temp_dir("saving-in");
    ASSERT_TRUE(save_clip_file(arm_clip(), inputs_ + "/arm.clip").ok());
    dir_ = test::make_temp_dir("saving-out");
    path_ = dir_ + "/work.out";
    ASSERT_TRUE(write_file_atomic(path_, "the old work, which must survive\n").ok());
  }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
    if (!inputs_.empty()) std::filesystem::remove_all(inputs_);
  }

  // runs the command writing `out` under a shell prefix; checks one error line, then the old file
  void expect_refused(const std::string& shell_prefix, const std::string& out,
                      const std::string& reason) {
    const test::CommandResult r =
        test::run_command(shell_prefix + GetParam().command(inputs_, out));
    EXPECT_EQ(r.exit_code, GetParam().exit_on_failure) << r.err;
    EXPECT_EQ(r.err, GetParam().prefix + out + ": " + reason + "\n");
    EXPECT_EQ(slurp(path_), "the old work, which must survive\n");
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{"work.out"});
  }

  std::string inputs_, dir_, path_;
};

TEST_P(SavingCommands, WritesAndReplaces) {
  const test::CommandResult r = test::run_command(GetParam().command(inputs_, path_));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(path_), "the old work, which must survive\n");
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"work.out"});
}

TEST_P(SavingCommands, AFullDiskKeepsTheOldFile) {
  expect_refused("trap '' XFSZ; ulimit -f " + std::to_string(kFullDiskBlocks) + "; ", path_,
                 "write failed (File too large)");
}

TEST_P(SavingCommands, AnUnwritablePathKeepsTheOldFile) {
  expect_refused("", path_ + "/child", "cannot write (Not a directory)");
}

INSTANTIATE_TEST_SUITE_P(Commands, SavingCommands, ::testing::ValuesIn(command_writers()),
                         [](const ::testing::TestParamInfo<CommandWriter>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace marionette
