#include "marionette/media/video_encoder.hpp"

#include <gtest/gtest.h>

#include <vector>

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
    GTEST_SKIP() << "ffmpeg is not installed (apt-get install ffmpeg)";
  const std::string path = dir_ + "/out.mp4";
  Result<std::unique_ptr<VideoEncoder>> e = VideoEncoder::open(path, small());
  ASSERT_TRUE(e.ok()) << e.error();
  for (int i = 0; i < 5; ++i) ASSERT_TRUE((*e)->add_frame(frame(i * 50)).ok());
  EXPECT_FALSE(std::filesystem::exists(path));  // still under the temporary name
  EXPECT_EQ((*e)->temporary_path().parent_path(), std::filesystem::path(dir_));
  const Result<void> done = (*e)->finish();
  ASSERT_TRUE(done.ok()) << done.error();
  EXPECT_GT(std::filesystem::file_size(path), 0u);
  EXPECT_EQ(files_in(dir_), std::vector<std::string>{"out.mp4"});
}

TEST_F(VideoEncoderTest, AnAbandonedVideoLeavesNothing) {
  if (!program_on_path("ffmpeg"))
    GTEST_SKIP() << "ffmpeg is not installed (apt-get install ffmpeg)";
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
  if (!program_on_path("ffmpeg")) return;
  Result<std::unique_ptr<VideoEncoder>> ok = VideoEncoder::open(dir_ + "/out.mp4", small());
  ASSERT_TRUE(ok.ok()) << ok.error();
  const Result<void> wrong = (*ok)->add_frame(std::vector<std::uint8_t>(10));
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().find("frame 1 has 10 bytes, expected 3072"), std::string::npos)
      << wrong.error();
}

TEST_F(VideoEncoderTest, AnUnwritableFolderIsOneLine) {
  Result<std::unique_ptr<VideoEncoder>> e = VideoEncoder::open("/nonexistent-dir/out.mp4", small());
  if (!program_on_path("ffmpeg")) return;  // then the missing ffmpeg is reported first
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().find("cannot write /nonexistent-dir/out.mp4"), std::string::npos)
      << e.error();
}

}  // namespace
}  // namespace marionette
