// A tiny chart rasteriser for marionette compare: an RGB canvas with rectangles, lines and text
// (stb_easy_font's glyph quads, drawn as rectangles), grouped bar charts and line charts on linear
// or log axes, written as PNG with stb_image_write.
//
// Coordinates are pixels, x right and y down, origin at the top-left corner. Nothing here knows
// about kinematics.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "marionette/formats/file_io.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette::media::plot {

struct Color {
  unsigned char r = 0, g = 0, b = 0;
};

struct Rect {
  int x = 0, y = 0, w = 0, h = 0;
};

class Canvas {
 public:
  Canvas(int width, int height, Color background);

  int width() const { return width_; }
  int height() const { return height_; }
  Color pixel(int x, int y) const;

  // Pixels outside the canvas are ignored by every drawing call.
  void fill_rect(int x, int y, int w, int h, Color c);
  // A line of the given width (pixels), stamped as squares along its length.
  void line(double x0, double y0, double x1, double y1, Color c, double width = 1.0);
  // Text with its top-left corner at (x, y), each glyph pixel `scale` pixels wide.
  void text(int x, int y, std::string_view s, Color c, int scale = 2);
  static int text_width(std::string_view s, int scale = 2);
  static int text_height(int scale = 2) { return 8 * scale; }

  // Writes the canvas as a PNG; false with a message naming the file if it cannot. Also false
  // ("built without stb_image_write") when the build found no stb.
  bool write_png(const std::filesystem::path& path, std::string& error) const;
  // Writes the canvas as a PNG into `file` and commits it (image.hpp's write_png).
  Result<void> write_png(AtomicFile& file) const;

 private:
  int width_, height_;
  std::vector<unsigned char> rgb_;
};

// Whether write_png can work (stb_image_write was found when building).
bool png_supported();

// One series of a chart: a name for the legend, a colour, and values (NaN = missing).
struct Series {
  std::string name;
  Color color;
  std::vector<double> x;  // line charts only
  std::vector<double> y;
  bool dashed = false;
};

struct Axes {
  std::string title;
  std::string y_label;  // drawn under the title
  bool log_y = true;
  bool log_x = false;   // line charts only
  std::string x_label;  // line charts only
  double floor = 0.0;   // log axes: values below this count as zero (drawn as "0" marks)
};

// Bars grouped by `groups` (x axis labels), one bar per series in each group; y is series[s].y[g].
// Non-positive values on a log axis are drawn as a "0" at the floor, missing ones as nothing.
void bar_chart(Canvas& canvas, Rect area, const Axes& axes, const std::vector<std::string>& groups,
               const std::vector<Series>& series);

// Lines through (x[i], y[i]) per series, skipping missing or (on log axes) non-positive points.
void line_chart(Canvas& canvas, Rect area, const Axes& axes, const std::vector<Series>& series);

// A row of colour swatches with names, starting at (x, y).
void legend(Canvas& canvas, int x, int y, const std::vector<Series>& series);

// The compact label of a number for an axis ("1e-06" as "1e-6", "250", "0.5").
std::string tick_label(double value);

}  // namespace marionette::media::plot
