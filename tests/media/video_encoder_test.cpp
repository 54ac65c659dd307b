#include "marionette/media/video_encoder.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <vector>

#include "environment_skip.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

constexpr int kSide = 32;

std::vector<std::uint8_t> frame(int shade) {
  return std::vector<std::uint8_t>(kSide * kSide * 3, static_cast<std::uint8_t>(shade));
}

// The files in `dir` (none should be left behind but the video).
std::vector<std::string> files_in(const std::string& dir) {
  std::vector<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

VideoSettings small() {
  VideoSettings s;
  s.width = s.height = kSide;
  s.fps = 10;
  return s;
}

class VideoEncoderTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("video"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string dir_;
};

TEST_F(VideoEncoderTest, WritesAVideoUnderItsNameOnlyWhenFinished) {
  if (!program_on_path("ffmpeg"))
    MARIONETTE_SKIP() << "ffmpeg is not installed (apt-get install ffmpeg)";
  const std::string path = dir_ + "/out.mp4";
  Result<std::unique_ptr<VideoEncoder>> e = VideoEncoder::open(path, small());
  ASSERT_TRUE(e.ok()) << e.error();
  for (int i = 0; i < 5; ++i) ASSERT_TRUE((*e)->add_frame(frame(i * 50)).ok());
  EXPECT_FALSE(std::filesystem::exists(path));  // still under the temporary name
  EXPECT_EQ((*e)->temporary_path().parent_path(), std::filesystem::path(dir_));
  const Result<void> done = (*e)->finish();
  ASSERT_TRUE(done.ok()) << done.error();
  EXPECT_GT(std::filesystem::file_size(path), 0u);
  EXPECT_EQ(mp4_problem(path), "") << "ffmpeg's own video must pass the check";
  EXPECT_EQ(files_in(dir_), std::vector<std::string>{"out.mp4"});
}

TEST_F(VideoEncoderTest, AnAbandonedVideoLeavesNothing) {
  if (!program_on_path("ffmpeg"))
    MARIONETTE_SKIP() << "ffmpeg is not installed (apt-get install ffmpeg)";
  {
    Result<std::unique_ptr<VideoEncoder>> e = VideoEncoder::open(dir_ + "/out.mp4", small());
    ASSERT_TRUE(e.ok()) << e.error();
    ASSERT_TRUE((*e)->add_frame(frame(9)).ok());
  }
  EXPECT_TRUE(files_in(dir_).empty());
}

TEST_F(VideoEncoderTest, AMissingFfmpegIsOneLineAndWritesNothing) {
  VideoSettings s = small();
  s.ffmpeg = "marionette-no-such-ffmpeg";
  Result<std::unique_ptr<VideoEncoder>> e = VideoEncoder::open(dir_ + "/out.mp4", s);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().find("'marionette-no-such-ffmpeg' not found on PATH (install ffmpeg"),
            std::string::npos)
      << e.error();
  EXPECT_EQ(e.error().find('\n'), std::string::npos);
  EXPECT_TRUE(files_in(dir_).empty());
}

TEST_F(VideoEncoderTest, AFailingFfmpegIsAnErrorAndLeavesNothing) {
  // a stand-in that prints a message and exits 1 without reading its input
  const std::string fake = dir_ + "/fake-ffmpeg";
  {
    std::FILE* f = std::fopen(fake.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs("#!/bin/sh\necho 'Unknown encoder libx264' >&2\nexit 1\n", f);
    std::fclose(f);
    std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  }
  VideoSettings s = small();
  s.ffmpeg = fake;
  Result<std::unique_ptr<VideoEncoder>> e = VideoEncoder::open(dir_ + "/out.mp4", s);
  ASSERT_TRUE(e.ok()) << e.error();
  // the frames may fail to go through (the reader is gone) or finish() finds the exit status
  Result<void> r;
  for (int i = 0; i < 50 && r.ok(); ++i) r = (*e)->add_frame(frame(i));
  if (r.ok()) r = (*e)->finish();
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find(dir_ + "/out.mp4: ffmpeg"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("(ffmpeg: Unknown encoder libx264)"), std::string::npos) << r.error();
  EXPECT_EQ(r.error().find('\n'), std::string::npos);
  std::filesystem::remove(fake);
  EXPECT_TRUE(files_in(dir_).empty());
}

TEST_F(VideoEncoderTest, BadSettingsAndFramesAreRejected) {
  VideoSettings odd = small();
  odd.width = 33;
  Result<std::unique_ptr<VideoEncoder>> e = VideoEncoder::open(dir_ + "/out.mp4", odd);
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().find("even sizes"), std::string::npos) << e.error();
  VideoSettings slow = small();
  slow.fps = 0;
  EXPECT_FALSE(VideoEncoder::open(dir_ + "/out.mp4", slow).ok());
  if (!program_on_path("ffmpeg")) MARIONETTE_SKIP() << "ffmpeg is not installed";
  Result<std::unique_ptr<VideoEncoder>> ok = VideoEncoder::open(dir_ + "/out.mp4", small());
  ASSERT_TRUE(ok.ok()) << ok.error();
  const Result<void> wrong = (*ok)->add_frame(std::vector<std::uint8_t>(10));
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().find("frame 1 has 10 bytes, expected 3072"), std::string::npos)
      << wrong.error();
}

// A stand-in for ffmpeg that reads every frame, writes `mp4_bytes` (printf escapes) to its output
// (the last argument), prints nothing and exits with 0: what ffmpeg did on a full disk, where its
// own messages could not be written either.
std::string silent_ffmpeg(const std::string& dir, const std::string& mp4_bytes) {
  const std::string fake = dir + "/silent-ffmpeg";
  std::FILE* f = std::fopen(fake.c_str(), "w");
  std::fprintf(f,
               "#!/bin/sh\nfor last; do :; done\ncat >/dev/null\nprintf '%s' > \"$last\"\n"
               "head -c 4000 /dev/zero >> \"$last\"\nexit 0\n",
               mp4_bytes.c_str());
  std::fclose(f);
  std::filesystem::permissions(fake, std::filesystem::perms::owner_all);
  return fake;
}

// An ftyp box (32 bytes), then an mdat box that says 1 MiB and holds 4000 bytes.
constexpr const char* kTruncatedMp4 =
    "\\000\\000\\000\\040ftypisom\\000\\000\\002\\000isomiso2avc1mp41"
    "\\000\\020\\000\\000mdat";

TEST_F(VideoEncoderTest, ATruncatedVideoIsRefusedEvenWhenFfmpegSaysNothing) {
  const std::string path = dir_ + "/out.mp4";
  {
    std::ofstream old(path);
    old << "the old video\n";
  }
  VideoSettings s = small();
  s.ffmpeg = silent_ffmpeg(dir_, kTruncatedMp4);
  Result<std::unique_ptr<VideoEncoder>> e = VideoEncoder::open(path, s);
  ASSERT_TRUE(e.ok()) << e.error();
  for (int i = 0; i < 5; ++i) ASSERT_TRUE((*e)->add_frame(frame(i * 50)).ok());
  const Result<void> done = (*e)->finish();
  ASSERT_FALSE(done.ok());
  EXPECT_EQ(done.error(), path +
                              ": ffmpeg wrote an unfinished video (truncated: the 'mdat' box at "
                              "byte 32 ends 1044568 bytes past the end of the file)");
  std::ifstream in(path);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "the old video");
  EXPECT_EQ(files_in(dir_), (std::vector<std::string>{"out.mp4", "silent-ffmpeg"}));
}

TEST_F(VideoEncoderTest, WhileRecordingOnlyTheTemporaryIsOnDisk) {
  // ffmpeg's messages come back through a pipe: no log file beside the video
  if (!program_on_path("ffmpeg")) MARIONETTE_SKIP() << "ffmpeg is not installed";
  Result<std::unique_ptr<VideoEncoder>> e = VideoEncoder::open(dir_ + "/out.mp4", small());
  ASSERT_TRUE(e.ok()) << e.error();
  ASSERT_TRUE((*e)->add_frame(frame(1)).ok());
  const std::vector<std::string> names = files_in(dir_);
  ASSERT_EQ(names.size(), 1u);
  EXPECT_EQ(names[0].rfind(".out.mp4.partial-", 0), 0u) << names[0];
  EXPECT_EQ(std::filesystem::path(names[0]), (*e)->temporary_path().filename());
}

TEST_F(VideoEncoderTest, Mp4ProblemsAreFound) {
  const auto write = [&](const std::string& name, const std::string& bytes) {
    std::ofstream(dir_ + "/" + name, std::ios::binary) << bytes;
    return dir_ + "/" + name;
  };
  const auto box = [](const char* type, std::uint32_t size) {
    std::string b = {char(size >> 24), char(size >> 16), char(size >> 8), char(size)};
    return b + type + std::string(size - 8, 'x');
  };
  EXPECT_EQ(mp4_problem(write("whole", box("ftyp", 16) + box("moov", 24) + box("mdat", 40))), "");
  EXPECT_EQ(mp4_problem(write("empty", "")), "the file is empty");
  EXPECT_EQ(mp4_problem(write("no-moov", box("ftyp", 16) + box("mdat", 40))),
            "no 'moov' box (not a finished MP4)");
  std::string cut = box("ftyp", 16) + box("moov", 24) + box("mdat", 40);
  cut.resize(cut.size() - 10);
  EXPECT_EQ(mp4_problem(write("cut", cut)),
            "truncated: the 'mdat' box at byte 40 ends 10 bytes past the end of the file");
  EXPECT_EQ(
      mp4_problem(write("stray", box("ftyp", 16) + box("moov", 24) + box("mdat", 40) + "abc")),
      "truncated: 3 stray bytes at the end");
}

TEST_F(VideoEncoderTest, ADirectoryAtThePathIsNotReplaced) {
  if (!program_on_path("ffmpeg")) MARIONETTE_SKIP() << "ffmpeg is not installed";
  std::filesystem::create_directory(dir_ + "/out.mp4");
  Result<std::unique_ptr<VideoEncoder>> e = VideoEncoder::open(dir_ + "/out.mp4", small());
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(), dir_ + "/out.mp4: not a regular file (a directory), not replaced");
  EXPECT_EQ(files_in(dir_), std::vector<std::string>{"out.mp4"});
}

TEST_F(VideoEncoderTest, AnUnwritableFolderIsOneLine) {
  Result<std::unique_ptr<VideoEncoder>> e = VideoEncoder::open("/nonexistent-dir/out.mp4", small());
  if (!program_on_path("ffmpeg")) MARIONETTE_SKIP() << "ffmpeg is not installed";
  ASSERT_FALSE(e.ok());
  EXPECT_EQ(e.error(), "/nonexistent-dir/out.mp4: cannot write (No such file or directory)");
}

}  // namespace
}  // namespace marionette
