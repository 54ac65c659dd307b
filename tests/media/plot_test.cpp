#include "marionette/media/plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "environment_skip.hpp"
#include "run_command.hpp"

namespace marionette::media::plot {
namespace {

const Color kWhite{255, 255, 255};
const Color kRed{200, 0, 0};

bool same(Color a, Color b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}

// How many pixels of the rectangle have colour c.
int count(const Canvas& canvas, Rect r, Color c) {
  int n = 0;
  for (int y = r.y; y < r.y + r.h; ++y)
    for (int x = r.x; x < r.x + r.w; ++x) n += same(canvas.pixel(x, y), c) ? 1 : 0;
  return n;
}

TEST(Plot, RectanglesAreClippedToTheCanvas) {
  Canvas c(20, 10, kWhite);
  c.fill_rect(-5, -5, 10, 10, kRed);  // only [0, 5) x [0, 5) is on the canvas
  EXPECT_EQ(count(c, {0, 0, 20, 10}, kRed), 25);
  c.fill_rect(18, 8, 10, 10, kRed);
  EXPECT_EQ(count(c, {0, 0, 20, 10}, kRed), 29);
}

TEST(Plot, LinesCoverTheirEndsAndNothingFarAway) {
  Canvas c(50, 50, kWhite);
  c.line(5, 5, 45, 45, kRed, 1.0);
  EXPECT_TRUE(same(c.pixel(5, 5), kRed));
  EXPECT_TRUE(same(c.pixel(25, 25), kRed));
  EXPECT_TRUE(same(c.pixel(45, 45), kRed));
  EXPECT_TRUE(same(c.pixel(45, 5), kWhite));
  EXPECT_EQ(count(c, {0, 0, 50, 50}, kRed), 41);  // one pixel per column on a diagonal
  c.line(NAN, 0, 10, 10, kRed);                   // ignored, no crash
}

TEST(Plot, TextDrawsGlyphsOfTheReportedWidth) {
  if (!png_supported()) MARIONETTE_SKIP() << "built without stb";
  Canvas c(200, 40, kWhite);
  c.text(10, 10, "IK 42", kRed, 2);
  const int w = Canvas::text_width("IK 42", 2);
  EXPECT_GT(w, 20);
  EXPECT_GT(count(c, {10, 10, w, Canvas::text_height(2)}, kRed), 30);
  EXPECT_EQ(count(c, {10 + w + 2, 0, 200 - 12 - w, 40}, kRed), 0);
  EXPECT_EQ(Canvas::text_width("IK 42", 1) * 2, w);
}

TEST(Plot, TickLabelsAreShort) {
  EXPECT_EQ(tick_label(0.0), "0");
  EXPECT_EQ(tick_label(1e-6), "1e-6");
  EXPECT_EQ(tick_label(1e-12), "1e-12");
  EXPECT_EQ(tick_label(1e6), "1e6");
  EXPECT_EQ(tick_label(250.0), "250");
  EXPECT_EQ(tick_label(0.5), "0.5");
}

TEST(Plot, BarHeightsFollowALogAxis) {
  // 1e-3 and 1e-1: the axis spans exactly those decades, so the first bar has no height and
  // the second fills the plot box. The plot box starts 64 px in and ends 12 px short, so the
  // groups split at x = 64 + (400 - 76) / 2 = 226.
  Canvas c(400, 300, kWhite);
  const Series s{"s", kRed, {}, {1e-3, 1e-1}, false};
  bar_chart(c, {0, 0, 400, 300}, {"t", "", true, false, "", 0.0}, {"a", "b"}, {s});
  const int left = count(c, {0, 0, 226, 300}, kRed), right = count(c, {226, 0, 174, 300}, kRed);
  EXPECT_GT(right, 1000);
  EXPECT_LT(left, right / 20);
  // a zero on a log axis is a mark at the floor, a NaN nothing
  Canvas z(400, 300, kWhite);
  const Series zs{"s", kRed, {}, {0.0, NAN}, false};
  bar_chart(z, {0, 0, 400, 300}, {"t", "", true, false, "", 0.0}, {"a", "b"}, {zs});
  EXPECT_GT(count(z, {0, 0, 226, 300}, kRed), 0);
  EXPECT_EQ(count(z, {226, 0, 174, 300}, kRed), 0);
}

TEST(Plot, WritesAPng) {
  Canvas c(64, 32, kWhite);
  c.fill_rect(0, 0, 32, 32, kRed);
  const std::string path = test::make_temp_dir("plot") + "/x.png";
  std::string error;
  if (!png_supported()) {
    EXPECT_FALSE(c.write_png(path, error));
    EXPECT_NE(error.find("libstb-dev"), std::string::npos);
    MARIONETTE_SKIP() << "built without stb: only the refusal was checked";
  }
  ASSERT_TRUE(c.write_png(path, error)) << error;
  std::ifstream f(path, std::ios::binary);
  char sig[8] = {};
  f.read(sig, 8);
  EXPECT_EQ(std::string(sig, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_FALSE(c.write_png("/nonexistent/dir/x.png", error));
  EXPECT_EQ(error, "/nonexistent/dir/x.png: cannot write (No such file or directory)");
}

}  // namespace
}  // namespace marionette::media::plot
