// marionette record and demo, run as a user would: videos checked with ffprobe, frames compared
// pixel for pixel, ffmpeg missing or failing, bad scripts and options.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <fstream>
#include <sstream>
#include <thread>

#include "environment_skip.hpp"
#include "marionette/formats/clip_file.hpp"
#include "marionette/media/image.hpp"
#include "marionette/media/video_encoder.hpp"
#include "run_command.hpp"
#include "test_models.hpp"

extern char** environ;

namespace marionette {
namespace {

using test::marionette_exe;
using test::run_command;

// tests/data/demos/short.demo lasts 1 s: at 10 fps that is frames 0..10
constexpr int kShortFps = 10;
constexpr int kShortFrames = 11;

std::string demo_file(const std::string& name) {
  return test::test_data_dir() + "/demos/" + name;
}

std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// stderr without the progress lines
std::vector<std::string> messages(const std::string& err) {
  std::vector<std::string> lines;
  std::istringstream in(err);
  for (std::string line; std::getline(in, line);)
    if (line.find(": frame ") == std::string::npos || line.find(" fps, ETA ") == std::string::npos)
      lines.push_back(line);
  return lines;
}

// key=value lines of ffprobe about the first video stream and the container
std::map<std::string, std::string> probe(const std::string& video) {
  const auto r = run_command(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,nb_read_frames:format=duration -of "
      "default=noprint_wrappers=1 '" +
      video + "'");
  std::map<std::string, std::string> values;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);)
    if (const std::size_t eq = line.find('='); eq != std::string::npos)
      values[line.substr(0, eq)] = line.substr(eq + 1);
  return values;
}

bool have_ffmpeg() {
  return program_on_path("ffmpeg") && program_on_path("ffprobe");
}

class RecordCommand : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("record"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string out(const std::string& name) const { return dir_ + "/" + name; }
  std::string record(const std::string& args) const {
    return marionette_exe() + " record --demo " + demo_file("short.demo") + " --fps " +
           std::to_string(kShortFps) + " " + args;
  }
  std::string dir_;
};

TEST_F(RecordCommand, WritesAnH264VideoOfTheRightSizeFrameCountAndDuration) {
  if (!have_ffmpeg()) MARIONETTE_SKIP() << "ffmpeg/ffprobe not installed (apt-get install ffmpeg)";
  const auto r = run_command(record("--size 800x600 --video " + out("short.mp4")));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote " + out("short.mp4") + " (800x600, H.264, 11 frames at 10 fps"),
            std::string::npos)
      << r.out;
  // progress lines, the last one complete, and nothing else
  EXPECT_NE(r.err.find("marionette record: frame 11/11, "), std::string::npos) << r.err;
  EXPECT_TRUE(messages(r.err).empty()) << r.err;
  std::map<std::string, std::string> p = probe(out("short.mp4"));
  EXPECT_EQ(p["codec_name"], "h264");
  EXPECT_EQ(p["width"], "800");
  EXPECT_EQ(p["height"], "600");
  EXPECT_EQ(p["nb_read_frames"], std::to_string(kShortFrames));
  EXPECT_NEAR(std::stod(p.count("duration") ? p["duration"] : "0"),
              static_cast<double>(kShortFrames) / kShortFps, 0.02);
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"short.mp4"});  // no temporaries left
}

TEST_F(RecordCommand, TheSameDemoRecordedTwiceGivesTheSameFrames) {
  for (const char* run : {"a", "b"}) {
    const auto r = run_command(record("--size 160x120 --frames " + out(run)));
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_EQ(names_in(out(run)).size(), static_cast<std::size_t>(kShortFrames));
  }
  for (const char* frame : {"frame_000001.png", "frame_000006.png", "frame_000011.png"}) {
    const Result<media::Image> a = media::read_png(out("a") + "/" + frame);
    const Result<media::Image> b = media::read_png(out("b") + "/" + frame);
    ASSERT_TRUE(a.ok() && b.ok()) << frame;
    EXPECT_EQ(a->width, 160);
    EXPECT_EQ(a->rgb, b->rgb) << frame;
  }
  // and the drag shows: the first and last frames differ
  const Result<media::Image> first = media::read_png(out("a") + "/frame_000001.png");
  const Result<media::Image> last = media::read_png(out("a") + "/frame_000011.png");
  ASSERT_TRUE(first.ok() && last.ok());
  EXPECT_GT(media::compare_images(*first, *last, 16).fraction_over, 0.001);
}

TEST_F(RecordCommand, WithoutFfmpegTheFramesAreWrittenAndTheVideoIsOneLine) {
  // a PATH without ffmpeg
  const auto r =
      run_command("env PATH=/nonexistent " +
                  record("--size 160x120 --frames " + out("frames") + " --video " + out("v.mp4")));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::vector<std::string> lines = messages(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_NE(lines[0].find("marionette record: cannot write " + out("v.mp4") +
                          ": 'ffmpeg' not found on PATH"),
            std::string::npos)
      << lines[0];
  EXPECT_NE(lines[0].find("(the PNG frames were written)"), std::string::npos) << lines[0];
  EXPECT_EQ(names_in(out("frames")).size(), static_cast<std::size_t>(kShortFrames));
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"frames"});  // no video, no temporary
}

TEST_F(RecordCommand, AFailingFfmpegLeavesNoVideoButTheFrames) {
  // an ffmpeg that dies at once, first on PATH
  const std::string bin = out("bin");
  std::filesystem::create_directory(bin);
  {
    std::ofstream fake(bin + "/ffmpeg");
    fake << "#!/bin/sh\necho 'Conversion failed!' >&2\nexit 1\n";
  }
  std::filesystem::permissions(bin + "/ffmpeg", std::filesystem::perms::owner_all);
  const auto r =
      run_command("env PATH=" + bin + ":/usr/bin:/bin " +
                  record("--size 160x120 --frames " + out("frames") + " --video " + out("v.mp4")));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  const std::vector<std::string> lines = messages(r.err);
  ASSERT_EQ(lines.size(), 1u) << r.err;
  EXPECT_NE(lines[0].find(out("v.mp4") + ": ffmpeg"), std::string::npos) << lines[0];
  EXPECT_NE(lines[0].find("(ffmpeg: Conversion failed!)"), std::string::npos) << lines[0];
  EXPECT_EQ(names_in(out("frames")).size(), static_cast<std::size_t>(kShortFrames));
  EXPECT_EQ(names_in(dir_), (std::vector<std::string>{"bin", "frames"}));
}

TEST_F(RecordCommand, TheDemoWithoutFfmpegIsOneLineAndLeavesNothing) {
  const auto r =
      run_command("env PATH=/nonexistent " + marionette_exe() + " demo --out " + out("d.mp4"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err.rfind("marionette demo: cannot write " + out("d.mp4") +
                            ": 'ffmpeg' not found on PATH (install ffmpeg",
                        0),
            0u)
      << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_TRUE(names_in(dir_).empty());
}

TEST_F(RecordCommand, AFullDiskKeepsTheOldVideo) {
  if (!have_ffmpeg()) MARIONETTE_SKIP() << "ffmpeg/ffprobe not installed (apt-get install ffmpeg)";
  {
    std::ofstream old(out("v.mp4"));
    old << "the old video\n";
  }
  // one block (512 or 1024 bytes): the video outgrows that
  const auto r =
      run_command("trap '' XFSZ; ulimit -f 1; " + record("--size 320x240 --video " + out("v.mp4")));
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_EQ(messages(r.err).size(), 1u) << r.err;
  std::ifstream in(out("v.mp4"));
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "the old video");
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"v.mp4"});
}

TEST_F(RecordCommand, BadScriptsAreOneLineWithFileAndLine) {
  struct Case {
    std::string demo;
    std::string message;
  } cases[] = {
      {demo_file("bad_syntax.demo"), demo_file("bad_syntax.demo") + ":4: expected 'wait SECONDS'"},
      {demo_file("bad_link.demo"),
       demo_file("bad_link.demo") +
           ":4: the character 'Ten-link planar chain' has no link 'nolink'"},
      {out("missing.demo"), out("missing.demo") + ": cannot open"},
  };
  for (const Case& c : cases) {
    const auto r = run_command(marionette_exe() + " record --demo " + c.demo + " --frames " +
                               out("f") + " --size 64x48");
    EXPECT_EQ(r.exit_code, 2) << c.demo;
    EXPECT_EQ(r.err.rfind("marionette record: " + c.message, 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out("f"))) << c.demo;
  }
}

TEST_F(RecordCommand, BadOptionsExitTwoWithOneLine) {
  const std::string short_demo = " --demo " + demo_file("short.demo");
  struct Case {
    std::string args;
    const char* message;
  } cases[] = {
      {"--video x.mp4", "expected exactly one of --demo NAME|FILE and --clip FILE"},
      {short_demo + " --clip a.clip --video x.mp4", "expected exactly one of"},
      {short_demo, "expected --video FILE and/or --frames DIR"},
      {short_demo + " --fps 0 --video x.mp4", "--fps: expected a whole number"},
      {short_demo + " --fps 30.5 --video x.mp4", "--fps: expected a whole number"},
      {short_demo + " --size 161x120 --video x.mp4", "--size: an H.264 video needs even sides"},
      {short_demo + " --size 8x8 --video x.mp4", "--size: expected WxH"},
      {"--clip a.clip --video x.mp4", "--clip needs --model"},
      {"--model arm2 --clip " + demo_file("nope.clip") + " --frames f", "nope.clip: cannot open"},
      {"--demo nosuchdemo --video x.mp4", "nosuchdemo.demo: cannot open"},
  };
  for (const Case& c : cases) {
    const auto r = run_command(marionette_exe() + " record " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST_F(RecordCommand, PlaysAClipFrameByFrame) {
  const Model arm = test::load_bundled("arm2.model");
  Clip clip = make_clip(arm.skeleton);
  set_key(clip, 0.0, {0.0, 0.0});
  set_key(clip, 0.5, {1.0, -0.5});
  ASSERT_TRUE(save_clip_file(clip, out("arm.clip")).ok());
  const auto r = run_command(marionette_exe() + " record --model arm2 --clip " + out("arm.clip") +
                             " --fps 10 --size 96x64 --frames " + out("f"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("wrote 6 frames (96x64) to " + out("f")), std::string::npos) << r.out;
  ASSERT_EQ(names_in(out("f")).size(), 6u);
  const Result<media::Image> first = media::read_png(out("f/frame_000001.png"));
  const Result<media::Image> last = media::read_png(out("f/frame_000006.png"));
  ASSERT_TRUE(first.ok() && last.ok());
  EXPECT_GT(media::compare_images(*first, *last, 16).fraction_over, 0.001);
}

TEST_F(RecordCommand, OnATerminalTheProgressLineIsUpdatedInPlace) {
  if (!program_on_path("script")) MARIONETTE_SKIP() << "no 'script' to run under a terminal";
  // script(1) gives the command a pseudo-terminal; what it printed comes back on stdout
  const auto r =
      run_command("script -qec \"" + record("--size 64x48 --frames " + out("f")) + "\" /dev/null");
  ASSERT_EQ(r.exit_code, 0) << r.out;
  EXPECT_NE(r.out.find("\rmarionette record: frame 1/11, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\rmarionette record: frame 11/11, "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\x1b[K"), std::string::npos) << r.out;
  // one line in all: the progress line ends once, at the last frame
  EXPECT_EQ(r.out.find("\nmarionette record: frame"), std::string::npos) << r.out;
}

// Starts `marionette record ... --video VIDEO` as its own process with the default signal
// actions (a shell would start it with SIGINT ignored in the background), waits until ffmpeg is
// writing the video's temporary, sends `signal_number`, and returns the wait status.
int record_and_interrupt(const std::string& dir, const std::string& video, int signal_number) {
  std::vector<std::string> args = {marionette_exe(), "record", "--demo",  "highlight",
                                   "--size",         "64x48",  "--video", video};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawnattr_t attributes;
  posix_spawnattr_init(&attributes);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attributes, &defaults);
  posix_spawnattr_setflags(&attributes, POSIX_SPAWN_SETSIGDEF);
  pid_t pid = -1;
  const int spawned = posix_spawn(&pid, argv[0], &actions, &attributes, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attributes);
  if (spawned != 0) return -1;
  // the temporary holds frames: ffmpeg has started writing it
  for (int i = 0; i < 600; ++i) {
    bool writing = false;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      writing = writing || (e.path().filename().string().find(".partial-") != std::string::npos &&
                            e.file_size() > 0);
    if (writing) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ::kill(pid, signal_number);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

TEST_F(RecordCommand, AnInterruptLeavesNoPartialFilesOrLogs) {
  if (!have_ffmpeg()) MARIONETTE_SKIP() << "ffmpeg/ffprobe not installed (apt-get install ffmpeg)";
  {
    std::ofstream old(out("v.mp4"));
    old << "the old video\n";
  }
  for (int signal_number : {SIGINT, SIGTERM}) {
    const int status = record_and_interrupt(dir_, out("v.mp4"), signal_number);
    // it ends as the signal says (a shell sees 130 for Ctrl+C), after removing what it made
    ASSERT_TRUE(WIFSIGNALED(status)) << "status " << status;
    EXPECT_EQ(WTERMSIG(status), signal_number);
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{"v.mp4"}) << "signal " << signal_number;
    // ffmpeg was stopped too: nothing appears later
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    EXPECT_EQ(names_in(dir_), std::vector<std::string>{"v.mp4"}) << "signal " << signal_number;
    std::ifstream in(out("v.mp4"));
    std::string content;
    std::getline(in, content);
    EXPECT_EQ(content, "the old video");
  }
}

TEST_F(RecordCommand, HelpListsTheOptions) {
  const auto r = run_command(marionette_exe() + " record --help");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* opt : {"--demo NAME|FILE", "--clip FILE", "--fps N", "--frames DIR",
                          "--video FILE", "--size WxH", "--model FILE"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  const auto top = run_command(marionette_exe() + " --help");
  EXPECT_NE(top.out.find("  record "), std::string::npos);
  EXPECT_NE(top.out.find("  demo "), std::string::npos);
}

}  // namespace
}  // namespace marionette
