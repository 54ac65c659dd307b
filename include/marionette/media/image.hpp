// RGB images: frames as the renderer produces them, PNG files, and comparisons with a tolerance.
//
// Rows are stored top row first (the OpenGL framebuffer and the OSMesa buffer are bottom-up;
// read_framebuffer flips them), 3 bytes per pixel, no padding.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "marionette/formats/file_io.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette::media {

struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  // width * height * 3

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgb(static_cast<std::size_t>(w) * h * 3, 0) {}
  const std::uint8_t* at(int x, int y) const {
    return rgb.data() + (static_cast<std::size_t>(y) * width + x) * 3;
  }
};

// Writes a PNG atomically (file_io.hpp's AtomicFile: a failed write leaves an existing file
// intact); errors name the path.
Result<void> write_png(const Image& image, const std::filesystem::path& path);
// Writes a PNG into `file` and commits it (the caller created it, e.g. before a long run, so that
// a path that cannot be written is found first).
Result<void> write_png(const Image& image, AtomicFile& file);
// Reads a PNG as RGB, or "PATH: not a readable PNG (reason)".
Result<Image> read_png(const std::filesystem::path& path);

struct ImageDiff {
  bool same_size = false;
  double mean_abs = 0.0;       // mean |a - b| over all channels, 0..255
  int max_abs = 0;             // largest channel difference
  double fraction_over = 0.0;  // fraction of pixels with a channel differing by > threshold
};
// Per-channel differences of two images; `threshold` is for fraction_over.
ImageDiff compare_images(const Image& a, const Image& b, int threshold);

}  // namespace marionette::media
