// Every command that writes a file, run as a user would (issue 17, items 10, 11 and 13): it
// writes and replaces; on a full disk, an unwritable path, a directory or FIFO at the path, it
// prints one line and exits 1 (the rule for every command: 2 bad input, 1 failure to write or
// run), and the old file is whole, with no temporary left beside it; a symbolic link is written
// through and the old file's permissions kept. The window's files (--state-out, --screenshot-out)
// are checked under Xvfb in tests/app/window_e2e_test.cpp.
//
// A full disk is the file size limit (`ulimit -f 0`, SIGXFSZ ignored: write() fails
// with EFBIG), which works for root too and reaches ffmpeg, a child process. The command's
// output goes through a pipe, which the limit does not reach.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <sstream>

#include "environment_skip.hpp"
#include "marionette/formats/clip_file.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/media/video_encoder.hpp"
#include "run_command.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

constexpr const char* kOld = "the old work, which must survive\n";
// `command` on a full disk, its stdout and stderr merged through a pipe, its exit status kept
// (Mesa's shader cache, which would meet the same limit, is left out of it)
std::string on_a_full_disk(const std::string& command) {
  return "bash -o pipefail -c \"(trap '' XFSZ; ulimit -f 0; export "
         "MESA_SHADER_CACHE_DISABLE=true; " +
         command + ") 2>&1 | cat\"";
}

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

// stderr without the progress lines of record and damping-study
std::vector<std::string> messages(const std::string& err) {
  std::vector<std::string> lines;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);) {
    const bool progress = (line.find(": frame ") != std::string::npos &&
                           line.find(" fps, ETA ") != std::string::npos) ||
                          line.find(" runs, ") != std::string::npos;
    if (!progress) lines.push_back(line);
  }
  return lines;
}

// A command line that writes the file OUT (whose name is `file_name`); its inputs live outside
// OUT's folder.
struct CommandWriter {
  std::string name;
  std::string file_name;
  std::string (*command)(const std::string& inputs, const std::string& out);
  std::string prefix;  // of its error line
  bool needs_headless = false;
  bool needs_ffmpeg = false;
};

std::string exe() {
  return test::marionette_exe();
}
std::string parent(const std::string& path) {
  return std::filesystem::path(path).parent_path().string();
}

std::vector<CommandWriter> command_writers() {
  return {
      {"export_bvh", "work.out",
       [](const std::string& inputs, const std::string& out) {
         return exe() + " export-bvh --model arm2 --clip " + inputs + "/arm.clip --out " + out;
       },
       "marionette export-bvh: "},
      {"ik_protocol_batch", "work.out",
       [](const std::string&, const std::string& out) {
         return exe() + " ik-protocol --model ur5_like --samples 20 --write-batch " + out;
       },
       "marionette ik-protocol: "},
      {"render_png", "work.out",
       [](const std::string&, const std::string& out) {
         return exe() + " render --model arm2 --size 320x240 --out " + out;
       },
       "marionette render: ", true},
      {"record_video", "work.out",
       [](const std::string&, const std::string& out) {
         return exe() + " record --demo " + test::test_data_dir() +
                "/demos/short.demo --fps 10 --size 64x48 --video " + out;
       },
       "marionette record: ", true, true},
      {"compare_csv", "compare.csv",
       [](const std::string&, const std::string& out) {
         return exe() +
                " compare --models arm2 --solvers dls --warmup 1 --steps 2 --hold 2 --trials 1 "
                "--deltas 1e-3,1e-2 --out-dir " +
                parent(out);
       },
       "marionette compare: "},
      {"compare_png", "compare.png",
       [](const std::string&, const std::string& out) {
         return exe() +
                " compare --models arm2 --solvers dls --warmup 1 --steps 2 --hold 2 --trials 1 "
                "--deltas 1e-3,1e-2 --out-dir " +
                parent(out);
       },
       "marionette compare: "},
      {"damping_study_csv", "work.out",
       [](const std::string& inputs, const std::string& out) {
         return exe() +
                " damping-study --models arm2 --deltas 1e-3:1e-2:3 --frames 3 --hold 2 --guard "
                "off --out-png " +
                inputs + "/d.png --out-csv " + out;
       },
       "marionette damping-study: "},
      {"damping_study_png", "work.out",
       [](const std::string& inputs, const std::string& out) {
         return exe() +
                " damping-study --models arm2 --deltas 1e-3:1e-2:3 --frames 3 --hold 2 --guard "
                "off --out-csv " +
                inputs + "/d.csv --out-png " + out;
       },
       "marionette damping-study: "},
  };
}

void PrintTo(const CommandWriter& w, std::ostream* out) {
  *out << w.name;
}

class SavingCommands : public ::testing::TestWithParam<CommandWriter> {
 protected:
  void SetUp() override {
#ifndef MARIONETTE_HAVE_HEADLESS
    if (GetParam().needs_headless) MARIONETTE_SKIP() << "built without the headless renderer";
#endif
    if (GetParam().needs_ffmpeg && !program_on_path("ffmpeg"))
      MARIONETTE_SKIP() << "ffmpeg is not installed (apt-get install ffmpeg)";
    inputs_ = test::make_temp_dir("saving-in");
    Clip clip = make_clip(test::load_bundled("arm2.model").skeleton);
    for (int i = 0; i < 40; ++i) set_key(clip, 0.1 * i, {0.01 * i, -0.02 * i});
    ASSERT_TRUE(save_clip_file(clip, inputs_ + "/arm.clip").ok());
    dir_ = test::make_temp_dir("saving-out");
    path_ = dir_ + "/" + GetParam().file_name;
    ASSERT_TRUE(write_file_atomic(path_, kOld).ok());
  }
  void TearDown() override {
    if (!dir_.empty()) std::filesystem::remove_all(dir_);
    if (!inputs_.empty()) std::filesystem::remove_all(inputs_);
  }

  // runs the command writing `out` (through `wrap`): exit 1, one error line naming the command
  // and containing `reason`, the old file whole and nothing else beside it
  void expect_refused(std::string (*wrap)(const std::string&), const std::string& out,
                      const std::string& reason) {
    const std::string command = GetParam().command(inputs_, out) + " </dev/null";
    const test::CommandResult r = test::run_command(wrap ? wrap(command) : command);
    EXPECT_EQ(r.exit_code, 1) << r.err;
    // merged by on_a_full_disk: the error line is among stdout's
    const std::vector<std::string> lines = messages(r.err.empty() ? r.out : r.err);
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_EQ(lines[0].rfind(GetParam().prefix, 0), 0u) << lines[0];
    EXPECT_NE(lines[0].find(reason), std::string::npos) << lines[0];
    EXPECT_EQ(r.out.find("wrote " + out), std::string::npos) << r.out;
    for (const std::string& line : messages(r.out))
      EXPECT_EQ(line.rfind("wrote ", 0), std::string::npos) << "not an error line: " << line;
    EXPECT_EQ(slurp(path_), kOld);
  }
  void expect_nothing_else() {
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{GetParam().file_name});
  }

  std::string inputs_, dir_, path_;
};

TEST_P(SavingCommands, WritesAndReplaces) {
  const test::CommandResult r = test::run_command(GetParam().command(inputs_, path_));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(slurp(path_), kOld);
  if (GetParam().name.rfind("compare", 0) != 0) expect_nothing_else();
}

TEST_P(SavingCommands, AFullDiskKeepsTheOldFileAndExitsOne) {
  expect_refused(on_a_full_disk, path_, GetParam().needs_ffmpeg ? "ffmpeg" : "(File too large)");
  expect_nothing_else();
}

TEST_P(SavingCommands, AnUnwritablePathKeepsTheOldFileAndExitsOne) {
  // a path through a regular file (for compare, its --out-dir is the file)
  expect_refused(nullptr, path_ + "/" + GetParam().file_name, path_);
  expect_nothing_else();
}

TEST_P(SavingCommands, ADirectoryOrFifoAtThePathIsNotReplacedAndExitsOne) {
  const std::string sub = dir_ + "/sub", fifo = sub + "/" + GetParam().file_name;
  std::filesystem::create_directory(sub);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  expect_refused([](const std::string& c) { return "timeout 60 " + c; }, fifo,
                 "not a regular file (a FIFO), not replaced");
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  std::filesystem::remove(fifo);
  std::filesystem::create_directory(fifo);
  expect_refused(nullptr, fifo, "not a regular file (a directory), not replaced");
  EXPECT_TRUE(std::filesystem::is_directory(fifo));
  EXPECT_TRUE(std::filesystem::is_empty(fifo));
  std::filesystem::remove_all(sub);
  expect_nothing_else();
}

// The commands whose OUT is the file's own path (compare names its files itself in --out-dir).
class SavingThroughLinks : public SavingCommands {};
std::vector<CommandWriter> link_writers() {
  std::vector<CommandWriter> writers;
  for (const CommandWriter& w : command_writers())
    if (w.name.rfind("compare", 0) != 0) writers.push_back(w);
  return writers;
}

TEST_P(SavingThroughLinks, ALinkIsWrittenThroughAndThePermissionsKept) {
  // OUT is a link (in its own folder) to the old file, which only its owner may read
  std::filesystem::permissions(
      path_, std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  const std::string links = dir_ + "/links", link = links + "/out";
  std::filesystem::create_directory(links);
  std::filesystem::create_symlink(path_, link);
  const test::CommandResult r = test::run_command(GetParam().command(inputs_, link));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::is_symlink(link));
  EXPECT_NE(slurp(path_), kOld);
  EXPECT_EQ(std::filesystem::status(path_).permissions() & std::filesystem::perms::all,
            std::filesystem::perms::owner_read | std::filesystem::perms::owner_write);
  EXPECT_EQ(names_in(links), std::vector<std::string>{"out"});
  std::filesystem::remove_all(links);
  expect_nothing_else();
}

INSTANTIATE_TEST_SUITE_P(Commands, SavingCommands, ::testing::ValuesIn(command_writers()),
                         [](const ::testing::TestParamInfo<CommandWriter>& info) {
                           return info.param.name;
                         });
INSTANTIATE_TEST_SUITE_P(Commands, SavingThroughLinks, ::testing::ValuesIn(link_writers()),
                         [](const ::testing::TestParamInfo<CommandWriter>& info) {
                           return info.param.name;
                         });

}  // namespace
}  // namespace marionette
