#include "image.hpp"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cstdlib>
#include <memory>
#include <string>

#include "gl.hpp"
#include "marionette/file_io.hpp"

namespace marionette::render {
namespace {

void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::string*>(context);
  out->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}

}  // namespace

Image read_framebuffer(int width, int height) {
  // read as RGBA, the framebuffer's own layout (a copy; RGB would be converted by the driver),
  // into a buffer not zeroed first, then dropped to RGB and flipped top row first here
  const std::size_t row_pixels = static_cast<std::size_t>(width);
  std::unique_ptr<std::uint8_t[]> rgba(new std::uint8_t[row_pixels * height * 4]);
  GL_CHECK(glPixelStorei(GL_PACK_ALIGNMENT, 4));
  GL_CHECK(glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.get()));
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* in = rgba.get() + (height - 1 - y) * row_pixels * 4;
    std::uint8_t* out = image.rgb.data() + static_cast<std::size_t>(y) * row_pixels * 3;
    for (std::size_t x = 0; x < row_pixels; ++x, in += 4, out += 3) {
      out[0] = in[0];
      out[1] = in[1];
      out[2] = in[2];
    }
  }
  return image;
}

Result<void> write_png(const Image& image, const std::filesystem::path& path) {
  std::string bytes;
  if (!stbi_write_png_to_func(append_bytes, &bytes, image.width, image.height, 3, image.rgb.data(),
                              image.width * 3))
    return make_error(path.string() + ": cannot encode the PNG");
  return write_file_atomic(path, bytes);
}

Result<Image> read_png(const std::filesystem::path& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 3);
  if (!data) {
    const char* why = stbi_failure_reason();
    return make_error(path.string() + ": not a readable PNG (" + (why ? why : "unknown") + ")");
  }
  Image image(w, h);
  std::copy_n(data, image.rgb.size(), image.rgb.data());
  stbi_image_free(data);
  return image;
}

ImageDiff compare_images(const Image& a, const Image& b, int threshold) {
  ImageDiff d;
  d.same_size = a.width == b.width && a.height == b.height && a.rgb.size() == b.rgb.size();
  if (!d.same_size || a.rgb.empty()) return d;
  double sum = 0.0;
  std::size_t over = 0;
  for (std::size_t p = 0; p < a.rgb.size(); p += 3) {
    int worst = 0;
    for (std::size_t c = 0; c < 3; ++c) {
      const int diff = std::abs(int(a.rgb[p + c]) - int(b.rgb[p + c]));
      sum += diff;
      worst = std::max(worst, diff);
    }
    d.max_abs = std::max(d.max_abs, worst);
    if (worst > threshold) ++over;
  }
  d.mean_abs = sum / static_cast<double>(a.rgb.size());
  d.fraction_over = static_cast<double>(over) / static_cast<double>(a.rgb.size() / 3);
  return d;
}

}  // namespace marionette::render
