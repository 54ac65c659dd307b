#include "marionette/media/image.hpp"

#ifdef MARIONETTE_HAVE_STB
#include <stb/stb_image.h>
#include <stb/stb_image_write.h>
#endif

#include <algorithm>
#include <cstdlib>
#include <string>

#include "marionette/formats/file_io.hpp"

namespace marionette::media {
namespace {

#ifdef MARIONETTE_HAVE_STB
void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::string*>(context);
  out->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}
#endif

}  // namespace

Result<void> write_png(const Image& image, const std::filesystem::path& path) {
  Result<AtomicFile> file = AtomicFile::create(path);
  if (!file) return make_error(file.error());
  return write_png(image, *file);
}

#ifdef MARIONETTE_HAVE_STB
Result<void> write_png(const Image& image, AtomicFile& file) {
  std::string bytes;
  if (!stbi_write_png_to_func(append_bytes, &bytes, image.width, image.height, 3, image.rgb.data(),
                              image.width * 3)) {
    file.discard();
    return make_error(file.path().string() + ": cannot encode the PNG");
  }
  if (Result<void> w = file.write(bytes); !w) return w;
  return file.commit();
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

#else
Result<void> write_png(const Image&, AtomicFile& file) {
  file.discard();
  return make_error(file.path().string() +
                    ": built without stb_image_write (Debian: libstb-dev), no PNG written");
}

Result<Image> read_png(const std::filesystem::path& path) {
  return make_error(path.string() +
                    ": built without stb_image (Debian: libstb-dev), cannot read PNGs");
}
#endif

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

}  // namespace marionette::media
