#include "marionette/render/framebuffer.hpp"

#include <memory>

#include "gl.hpp"

namespace marionette::render {

media::Image read_framebuffer(int width, int height) {
  // read as RGBA, the framebuffer's own layout (a copy; RGB would be converted by the driver),
  // into a buffer not zeroed first, then dropped to RGB and flipped top row first here
  const std::size_t row_pixels = static_cast<std::size_t>(width);
  std::unique_ptr<std::uint8_t[]> rgba(new std::uint8_t[row_pixels * height * 4]);
  GL_CHECK(glPixelStorei(GL_PACK_ALIGNMENT, 4));
  GL_CHECK(glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, rgba.get()));
  media::Image image(width, height);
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

}  // namespace marionette::render
