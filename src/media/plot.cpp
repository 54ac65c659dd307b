// The chart rasteriser of plot.hpp. Text comes from stb_easy_font (glyphs as quads, which are
// axis-aligned rectangles, so they are filled directly), Debian's libstb-dev; PNGs are written by
// image.hpp's write_png (atomically). Without stb the canvas still draws but write_png says it
// cannot.
#include "marionette/media/plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#ifdef MARIONETTE_HAVE_STB
#include <stb_easy_font.h>
#endif

#include "marionette/media/image.hpp"

namespace marionette::media::plot {
namespace {

// Layout of a chart inside its area, pixels.
constexpr int kTitleHeight = 40;   // title and y label
constexpr int kLeftMargin = 64;    // y tick labels
constexpr int kBottomMargin = 34;  // x tick labels
constexpr int kRightMargin = 12;
constexpr int kTickLength = 4;
constexpr double kBarFill = 0.8;     // share of a group's width its bars take
constexpr double kDashLength = 7.0;  // pixels on, then off

const Color kAxisColor{60, 60, 60};
const Color kGridColor{225, 225, 225};
const Color kTextColor{30, 30, 30};

// A y (or x) axis mapping values to [0, 1] of the plot box.
struct Scale {
  bool log = true;
  double lo = 0.0, hi = 1.0;  // log10 of the range when log

  double unit(double v) const {
    const double t = log ? std::log10(v) : v;
    return (t - lo) / (hi - lo);
  }
  bool shows(double v) const { return std::isfinite(v) && (!log || v > 0.0); }
  // tick values from lo to hi
  std::vector<double> ticks() const {
    std::vector<double> out;
    if (log) {
      const int decades = static_cast<int>(std::round(hi - lo));
      const int every = decades > 8 ? 2 : 1;
      for (int e = static_cast<int>(std::round(lo)); e <= static_cast<int>(std::round(hi));
           e += every)
        out.push_back(std::pow(10.0, e));
      return out;
    }
    const double span = hi - lo;
    const double raw = span / 5.0;
    const double mag = std::pow(10.0, std::floor(std::log10(raw)));
    const double step = raw / mag < 2.0 ? 2.0 * mag : raw / mag < 5.0 ? 5.0 * mag : 10.0 * mag;
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * span; v += step)
      out.push_back(std::abs(v) < 1e-12 * span ? 0.0 : v);
    return out;
  }
};

Scale make_scale(bool log, double vmin, double vmax) {
  Scale s;
  s.log = log;
  if (log) {
    if (!(vmin > 0.0) || !std::isfinite(vmax)) vmin = 0.1, vmax = 1.0;
    s.lo = std::floor(std::log10(vmin));
    s.hi = std::ceil(std::log10(vmax));
    if (s.hi <= s.lo) s.hi = s.lo + 1.0;
  } else {
    if (!std::isfinite(vmin) || !std::isfinite(vmax)) vmin = 0.0, vmax = 1.0;
    s.lo = std::min(0.0, vmin);
    s.hi = vmax > s.lo ? vmax + 0.05 * (vmax - s.lo) : s.lo + 1.0;
  }
  return s;
}

// the range of the values a scale will show
void extend(bool log, const std::vector<double>& values, double& vmin, double& vmax) {
  for (double v : values) {
    if (!std::isfinite(v) || (log && !(v > 0.0))) continue;
    vmin = std::min(vmin, v);
    vmax = std::max(vmax, v);
  }
}

Rect plot_box(Rect area) {
  return {area.x + kLeftMargin, area.y + kTitleHeight, area.w - kLeftMargin - kRightMargin,
          area.h - kTitleHeight - kBottomMargin};
}

// title, y label, box, horizontal grid and y ticks
void draw_frame(Canvas& c, Rect area, Rect box, const Axes& axes, const Scale& y) {
  c.text(area.x + 4, area.y + 4, axes.title, kTextColor, 2);
  c.text(area.x + 4, area.y + 4 + Canvas::text_height(2), axes.y_label, kAxisColor, 1);
  for (double t : y.ticks()) {
    const int py = box.y + box.h - static_cast<int>(std::lround(y.unit(t) * box.h));
    c.fill_rect(box.x, py, box.w, 1, kGridColor);
    c.fill_rect(box.x - kTickLength, py, kTickLength, 1, kAxisColor);
    const std::string label = tick_label(t);
    c.text(box.x - kTickLength - 2 - Canvas::text_width(label, 2), py - 7, label, kTextColor, 2);
  }
  c.fill_rect(box.x, box.y, 1, box.h + 1, kAxisColor);
  c.fill_rect(box.x, box.y + box.h, box.w, 1, kAxisColor);
}

}  // namespace

Canvas::Canvas(int width, int height, Color background)
    : width_(width), height_(height), rgb_(static_cast<std::size_t>(width) * height * 3) {
  for (std::size_t i = 0; i < rgb_.size(); i += 3)
    rgb_[i] = background.r, rgb_[i + 1] = background.g, rgb_[i + 2] = background.b;
}

Color Canvas::pixel(int x, int y) const {
  const std::size_t i = (static_cast<std::size_t>(y) * width_ + x) * 3;
  return {rgb_[i], rgb_[i + 1], rgb_[i + 2]};
}

void Canvas::fill_rect(int x, int y, int w, int h, Color c) {
  const int x0 = std::max(0, x), y0 = std::max(0, y);
  const int x1 = std::min(width_, x + w), y1 = std::min(height_, y + h);
  for (int py = y0; py < y1; ++py)
    for (int px = x0; px < x1; ++px) {
      const std::size_t i = (static_cast<std::size_t>(py) * width_ + px) * 3;
      rgb_[i] = c.r, rgb_[i + 1] = c.g, rgb_[i + 2] = c.b;
    }
}

void Canvas::line(double x0, double y0, double x1, double y1, Color c, double width) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
  // stamp a width x width square every half pixel along the segment
  const double length = std::hypot(x1 - x0, y1 - y0);
  const int steps = std::max(1, static_cast<int>(std::ceil(length * 2.0)));
  const int w = std::max(1, static_cast<int>(std::lround(width)));
  for (int i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const int px = static_cast<int>(std::lround(x0 + t * (x1 - x0))) - w / 2;
    const int py = static_cast<int>(std::lround(y0 + t * (y1 - y0))) - w / 2;
    fill_rect(px, py, w, w, c);
  }
}

void Canvas::text(int x, int y, std::string_view s, Color c, int scale) {
#ifdef MARIONETTE_HAVE_STB
  // each quad is 4 vertices of (x, y, z, packed colour) = 16 bytes; stb wants a mutable string
  static thread_local std::vector<float> quads(4 * 4 * 1000);
  std::string copy(s);
  unsigned char color[4] = {c.r, c.g, c.b, 255};
  const int n = stb_easy_font_print(0.0f, 0.0f, copy.data(), color, quads.data(),
                                    static_cast<int>(quads.size() * sizeof(float)));
  for (int q = 0; q < n; ++q) {
    const float* v = quads.data() + 16 * q;
    const int qx0 = static_cast<int>(v[0]), qy0 = static_cast<int>(v[1]);
    const int qx1 = static_cast<int>(v[8]), qy1 = static_cast<int>(v[9]);
    fill_rect(x + qx0 * scale, y + qy0 * scale, (qx1 - qx0) * scale, (qy1 - qy0) * scale, c);
  }
#else
  (void)x, (void)y, (void)s, (void)c, (void)scale;
#endif
}

int Canvas::text_width(std::string_view s, int scale) {
#ifdef MARIONETTE_HAVE_STB
  std::string copy(s);
  return stb_easy_font_width(copy.data()) * scale;
#else
  return static_cast<int>(s.size()) * 6 * scale;
#endif
}

bool Canvas::write_png(const std::filesystem::path& path, std::string& error) const {
  Image image(width_, height_);
  std::copy(rgb_.begin(), rgb_.end(), image.rgb.begin());
  Result<void> written = media::write_png(image, path);
  if (!written) error = written.error();
  return bool(written);
}

Result<void> Canvas::write_png(AtomicFile& file) const {
  Image image(width_, height_);
  std::copy(rgb_.begin(), rgb_.end(), image.rgb.begin());
  return media::write_png(image, file);
}

bool png_supported() {
#ifdef MARIONETTE_HAVE_STB
  return true;
#else
  return false;
#endif
}

std::string tick_label(double value) {
  char buf[32];
  if (value == 0.0) return "0";
  const double a = std::abs(value);
  if (a >= 1e-2 && a < 1e5) {
    std::snprintf(buf, sizeof buf, "%g", value);
    return buf;
  }
  // "1e-06" -> "1e-6"
  std::snprintf(buf, sizeof buf, "%.0e", value);
  std::string s = buf;
  const std::size_t e = s.find('e');
  if (e != std::string::npos) {
    std::string exponent = s.substr(e + 1);
    const bool negative = !exponent.empty() && exponent[0] == '-';
    if (!exponent.empty() && (exponent[0] == '-' || exponent[0] == '+')) exponent.erase(0, 1);
    while (exponent.size() > 1 && exponent[0] == '0') exponent.erase(0, 1);
    s = s.substr(0, e) + "e" + (negative ? "-" : "") + exponent;
  }
  return s;
}

void bar_chart(Canvas& c, Rect area, const Axes& axes, const std::vector<std::string>& groups,
               const std::vector<Series>& series) {
  double vmin = std::numeric_limits<double>::infinity(), vmax = -vmin;
  for (const Series& s : series) {
    std::vector<double> shown;
    for (double v : s.y) shown.push_back(v >= axes.floor ? v : 0.0);
    extend(axes.log_y, shown, vmin, vmax);
  }
  const Scale y = make_scale(axes.log_y, vmin, vmax);
  const Rect box = plot_box(area);
  draw_frame(c, area, box, axes, y);
  if (groups.empty() || series.empty()) return;

  // group labels: large, on alternating rows if they collide, small if even that does not fit
  const double group_w = static_cast<double>(box.w) / groups.size();
  int widest = 0;
  for (const std::string& g : groups) widest = std::max(widest, Canvas::text_width(g, 2));
  const bool stagger = widest > group_w - 4;
  const int label_scale = widest > 2.0 * group_w - 8 ? 1 : 2;

  const double bar_w = group_w * kBarFill / series.size();
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const double gx = box.x + g * group_w + group_w * (1.0 - kBarFill) / 2.0;
    for (std::size_t s = 0; s < series.size(); ++s) {
      if (g >= series[s].y.size()) continue;
      const double v = series[s].y[g];
      const int bx = static_cast<int>(std::lround(gx + s * bar_w));
      const int bw = std::max(1, static_cast<int>(std::lround(bar_w)) - 1);
      if (!std::isfinite(v)) continue;  // missing (a method that does not apply)
      if (!y.shows(v) || v < axes.floor) {
        // zero on a log axis: a mark at the floor
        c.fill_rect(bx, box.y + box.h - 2, bw, 2, series[s].color);
        c.text(bx + bw / 2 - 3, box.y + box.h - 12, "0", series[s].color, 1);
        continue;
      }
      const double u = std::clamp(y.unit(v), 0.0, 1.0);
      const int top = box.y + box.h - static_cast<int>(std::lround(u * box.h));
      c.fill_rect(bx, top, bw, box.y + box.h - top, series[s].color);
    }
    const std::string& label = groups[g];
    const int lw = Canvas::text_width(label, label_scale);
    const int row = stagger && g % 2 ? Canvas::text_height(label_scale) + 2 : 0;
    c.text(static_cast<int>(std::lround(box.x + (g + 0.5) * group_w)) - lw / 2,
           box.y + box.h + 8 + row, label, kTextColor, label_scale);
  }
}

void line_chart(Canvas& c, Rect area, const Axes& axes, const std::vector<Series>& series) {
  double ymin = std::numeric_limits<double>::infinity(), ymax = -ymin;
  double xmin = ymin, xmax = ymax;
  for (const Series& s : series) {
    extend(axes.log_y, s.y, ymin, ymax);
    extend(axes.log_x, s.x, xmin, xmax);
  }
  const Scale y = make_scale(axes.log_y, ymin, ymax);
  Scale x = make_scale(axes.log_x, xmin, xmax);
  if (!axes.log_x && std::isfinite(xmin)) x.lo = xmin, x.hi = xmax > xmin ? xmax : xmin + 1.0;
  const Rect box = plot_box(area);
  draw_frame(c, area, box, axes, y);
  // x ticks and label
  for (double t : x.ticks()) {
    const int px = box.x + static_cast<int>(std::lround(x.unit(t) * box.w));
    c.fill_rect(px, box.y + box.h, 1, kTickLength, kAxisColor);
    const std::string label = tick_label(t);
    c.text(px - Canvas::text_width(label, 2) / 2, box.y + box.h + 8, label, kTextColor, 2);
  }
  c.text(box.x + box.w - Canvas::text_width(axes.x_label, 1), area.y + area.h - 10, axes.x_label,
         kAxisColor, 1);
  // the lines
  for (const Series& s : series) {
    bool have = false;
    double px0 = 0.0, py0 = 0.0, dash = 0.0;
    for (std::size_t i = 0; i < s.x.size() && i < s.y.size(); ++i) {
      if (!x.shows(s.x[i]) || !y.shows(s.y[i])) {
        have = false;
        continue;
      }
      const double px = box.x + std::clamp(x.unit(s.x[i]), 0.0, 1.0) * box.w;
      const double py = box.y + box.h - std::clamp(y.unit(s.y[i]), 0.0, 1.0) * box.h;
      if (have && !s.dashed) c.line(px0, py0, px, py, s.color, 2.0);
      if (have && s.dashed) {
        // on for kDashLength, off for kDashLength, the phase carried from segment to segment
        const double len = std::hypot(px - px0, py - py0);
        for (double t = 0.0; t < len;) {
          const double phase = std::fmod(dash, 2.0 * kDashLength);
          const double run = std::min(
              len - t, phase < kDashLength ? kDashLength - phase : 2.0 * kDashLength - phase);
          if (phase < kDashLength) {
            const double a = t / len, b = (t + run) / len;
            c.line(px0 + a * (px - px0), py0 + a * (py - py0), px0 + b * (px - px0),
                   py0 + b * (py - py0), s.color, 2.0);
          }
          t += run, dash += run;
        }
      }
      if (s.x.size() < 40)
        c.fill_rect(static_cast<int>(px) - 2, static_cast<int>(py) - 2, 5, 5, s.color);
      px0 = px, py0 = py, have = true;
    }
  }
}

void legend(Canvas& c, int x, int y, const std::vector<Series>& series) {
  for (const Series& s : series) {
    c.fill_rect(x, y, 18, 14, s.color);
    c.text(x + 24, y, s.name, kTextColor, 2);
    x += 24 + Canvas::text_width(s.name, 2) + 24;
  }
}

}  // namespace marionette::media::plot
