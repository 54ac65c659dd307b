// marionette render, demo, and the no-display fallback, run as a user would.
#include <gtest/gtest.h>

#include "environment_skip.hpp"
#include "marionette/media/image.hpp"
#include "marionette/media/video_encoder.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

using test::marionette_exe;
using test::run_command;

class RenderCommand : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::make_temp_dir("render"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string out(const std::string& name) const { return dir_ + "/" + name; }
  std::string dir_;
};

TEST_F(RenderCommand, WritesAPngOfTheGivenSize) {
  const auto r =
      run_command(marionette_exe() + " render --model arm2 --size 320x200 --out " + out("a.png"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_NE(r.out.find("wrote " + out("a.png") + " (320x200, "), std::string::npos) << r.out;
  const Result<media::Image> image = media::read_png(out("a.png"));
  ASSERT_TRUE(image.ok()) << image.error();
  EXPECT_EQ(image->width, 320);
  EXPECT_EQ(image->height, 200);
}

TEST_F(RenderCommand, PoseCameraPinsAndPanelChangeTheImage) {
  const std::string base = marionette_exe() + " render --model chain10 --size 200x150 ";
  ASSERT_EQ(run_command(base + "--out " + out("rest.png")).exit_code, 0);
  ASSERT_EQ(run_command(base + "--q 0.3,0.3,0.3,0,0,0,0,0,0,0 --out " + out("q.png")).exit_code, 0);
  ASSERT_EQ(run_command(base + "--camera 30deg,20deg,5 --out " + out("cam.png")).exit_code, 0);
  ASSERT_EQ(run_command(base + "--pin link10:0,0,0.2=0.5,0,2 --out " + out("pin.png")).exit_code,
            0);
  ASSERT_EQ(run_command(base + "--ui --out " + out("ui.png")).exit_code, 0);
  const Result<media::Image> rest = media::read_png(out("rest.png"));
  ASSERT_TRUE(rest.ok());
  for (const char* name : {"q.png", "cam.png", "pin.png", "ui.png"}) {
    const Result<media::Image> other = media::read_png(out(name));
    ASSERT_TRUE(other.ok()) << name;
    EXPECT_GT(media::compare_images(*rest, *other, 16).fraction_over, 0.001) << name;
  }
  // and the same command twice draws the same pixels
  ASSERT_EQ(run_command(base + "--out " + out("again.png")).exit_code, 0);
  const Result<media::Image> again = media::read_png(out("again.png"));
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(media::compare_images(*rest, *again, 0).max_abs, 0);
}

TEST_F(RenderCommand, BadInputExitsTwoWithOneLine) {
  struct Case {
    const char* args;
    const char* message;
  } cases[] = {
      {"--model arm2", "missing required option '--out FILE'"},
      {"--model nope.model --out x.png", "nope.model"},
      {"--model arm2 --size 10x10 --out x.png", "--size: expected WxH"},
      {"--model arm2 --size 800 --out x.png", "--size: expected WxH"},
      {"--model arm2 --camera 1,2 --out x.png", "--camera: expected yaw,pitch,distance"},
      {"--model arm2 --camera 0,0,-3 --out x.png", "--camera: expected"},
      {"--model arm2 --camera 0,95deg,3 --out x.png", "pitch must be within"},
      {"--model arm2 --q 1,2,3 --out x.png", "--q: expected 2 numbers"},
      {"--model arm2 --pin nolink:0,0,0=0,0,0 --out x.png", "unknown link 'nolink'"},
      {"--model arm2 --mode xk --out x.png", "--mode: expected 'fk' or 'ik'"},
      {"--model arm2 --time soon --out x.png", "--time: expected a number"},
  };
  for (const Case& c : cases) {
    const auto r = run_command(marionette_exe() + " render " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

TEST_F(RenderCommand, UnwritableOutputIsAFailure) {
  const auto r =
      run_command(marionette_exe() + " render --model arm2 --out " + dir_ + "/no/such/dir/x.png");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("x.png"), std::string::npos) << r.err;
}

TEST_F(RenderCommand, DemoCommandWritesTheHighlightVideo) {
  if (!marionette::program_on_path("ffmpeg")) MARIONETTE_SKIP() << "ffmpeg not installed";
  const auto r = run_command(marionette_exe() + " demo --size 160x120 --out " + out("demo.mp4"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "marionette: demo video written to " + out("demo.mp4") + " (160x120, from " +
                       std::string(MARIONETTE_SOURCE_DIR) + "/demos/highlight.demo)\n");
  EXPECT_GT(std::filesystem::file_size(out("demo.mp4")), 1000u);
}

TEST_F(RenderCommand, WithoutADisplayTheDefaultSaysSoAndRecordsTheDemo) {
  if (!marionette::program_on_path("ffmpeg")) MARIONETTE_SKIP() << "ffmpeg not installed";
  const auto r = run_command("env -u DISPLAY TMPDIR=" + dir_ + " " + marionette_exe());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(
      r.out.rfind("marionette: no display (DISPLAY is not set): rendering the demo instead\n", 0),
      0u)
      << r.out;
  EXPECT_NE(r.out.find("demo video written to " + dir_ + "/marionette-demo.mp4 (800x600"),
            std::string::npos)
      << r.out;
  EXPECT_GT(std::filesystem::file_size(dir_ + "/marionette-demo.mp4"), 1000u);
}

TEST_F(RenderCommand, WithoutADisplayABadWindowOptionIsStillBadInput) {
  // the demo does not run: a typo gets its one line and exit 2, as with a display
  const auto r = run_command("env -u DISPLAY TMPDIR=" + dir_ + " " + marionette_exe() + " --bogus");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err,
            "marionette window: unknown option '--bogus' (see 'marionette window --help')\n");
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/marionette-demo.mp4"));
}

TEST_F(RenderCommand, HelpListsTheOptions) {
  const auto r = run_command(marionette_exe() + " render --help");
  ASSERT_EQ(r.exit_code, 0);
  for (const char* opt : {"--model FILE", "--q a,b,...", "--pin LINK:lx,ly,lz=wx,wy,wz",
                          "--camera yaw,pitch,distance", "--size WxH", "--ui", "--out FILE"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
  const auto top = run_command(marionette_exe() + " --help");
  EXPECT_NE(top.out.find("  render "), std::string::npos);
  EXPECT_NE(top.out.find("  window "), std::string::npos);
}

}  // namespace
}  // namespace marionette
