#include "marionette/media/image.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "run_command.hpp"

namespace marionette::media {
namespace {

Image gradient(int w, int h) {
  Image img(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = img.rgb.data() + (static_cast<std::size_t>(y) * w + x) * 3;
      p[0] = static_cast<std::uint8_t>(x * 255 / (w - 1));
      p[1] = static_cast<std::uint8_t>(y * 255 / (h - 1));
      p[2] = 77;
    }
  return img;
}

TEST(Image, PngRoundTripsExactly) {
  const std::string dir = test::make_temp_dir("png");
  const Image a = gradient(37, 21);
  ASSERT_TRUE(write_png(a, dir + "/a.png").ok());
  const Result<Image> b = read_png(dir + "/a.png");
  ASSERT_TRUE(b.ok()) << b.error();
  EXPECT_EQ(b->width, 37);
  EXPECT_EQ(b->height, 21);
  EXPECT_EQ(b->rgb, a.rgb);
  EXPECT_EQ(b->at(36, 0)[0], 255);  // top row first: row 0 is y = 0
  EXPECT_EQ(b->at(0, 20)[1], 255);
  std::filesystem::remove_all(dir);
}

TEST(Image, ReadErrorsNameTheFile) {
  const std::string dir = test::make_temp_dir("png");
  std::ofstream(dir + "/bad.png") << "not a png";
  const Result<Image> r = read_png(dir + "/bad.png");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("bad.png: not a readable PNG"), std::string::npos) << r.error();
  EXPECT_FALSE(read_png(dir + "/missing.png").ok());
  EXPECT_FALSE(write_png(gradient(4, 4), dir + "/no/such/dir/x.png").ok());
  std::filesystem::remove_all(dir);
}

TEST(Image, CompareCountsDifferences) {
  const Image a = gradient(10, 10);
  Image b = a;
  EXPECT_EQ(compare_images(a, b, 0).max_abs, 0);
  EXPECT_EQ(compare_images(a, b, 0).fraction_over, 0.0);
  b.rgb[0] = static_cast<std::uint8_t>(b.rgb[0] + 30);  // one channel of one pixel
  b.rgb[5 * 3 + 2] = static_cast<std::uint8_t>(b.rgb[5 * 3 + 2] - 10);
  const ImageDiff d = compare_images(a, b, 20);
  EXPECT_TRUE(d.same_size);
  EXPECT_EQ(d.max_abs, 30);
  EXPECT_DOUBLE_EQ(d.fraction_over, 0.01);  // 1 of 100 pixels differs by more than 20
  EXPECT_DOUBLE_EQ(d.mean_abs, 40.0 / 300.0);
  EXPECT_FALSE(compare_images(a, gradient(10, 11), 0).same_size);
}

}  // namespace
}  // namespace marionette::media
