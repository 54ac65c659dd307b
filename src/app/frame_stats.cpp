#include "marionette/app/frame_stats.hpp"

#include <algorithm>
#include <numeric>

namespace marionette::app {
namespace {

constexpr double kMilliseconds = 1000.0;  // per second

}  // namespace

void FrameStats::add(double work_seconds, double start_seconds, double update_seconds,
                     double draw_seconds) {
  if (work_.size() >= kMaxFrames) return;
  work_.push_back(work_seconds);
  start_.push_back(start_seconds);
  update_.push_back(update_seconds);
  draw_.push_back(draw_seconds);
}

double FrameStats::recent_mean_ms(const std::vector<double>& seconds) {
  if (seconds.empty()) return 0.0;
  const std::size_t n = std::min<std::size_t>(seconds.size(), kRecentFrames);
  return kMilliseconds * std::accumulate(seconds.end() - n, seconds.end(), 0.0) / n;
}

double FrameStats::recent_update_ms() const {
  return recent_mean_ms(update_);
}

double FrameStats::recent_draw_ms() const {
  return recent_mean_ms(draw_);
}

double FrameStats::recent_work_ms() const {
  return recent_mean_ms(work_);
}

double FrameStats::recent_fps() const {
  const std::size_t n = std::min<std::size_t>(start_.size(), kRecentFrames);
  if (n < 2) return 0.0;
  const double span = start_.back() - start_[start_.size() - n];
  return span > 0.0 ? (n - 1) / span : 0.0;
}

FrameStats::Summary FrameStats::summary() const {
  Summary s;
  if (work_.size() <= static_cast<std::size_t>(kWarmupFrames)) return s;
  std::vector<double> w(work_.begin() + kWarmupFrames, work_.end());
  s.frames = static_cast<int>(w.size());
  s.mean_ms = kMilliseconds * std::accumulate(w.begin(), w.end(), 0.0) / w.size();
  s.mean_update_ms = kMilliseconds *
                     std::accumulate(update_.begin() + kWarmupFrames, update_.end(), 0.0) /
                     w.size();
  s.mean_draw_ms =
      kMilliseconds * std::accumulate(draw_.begin() + kWarmupFrames, draw_.end(), 0.0) / w.size();
  std::sort(w.begin(), w.end());
  s.median_ms = kMilliseconds * w[w.size() / 2];
  s.p95_ms = kMilliseconds * w[std::min(w.size() - 1, w.size() * 95 / 100)];
  s.max_ms = kMilliseconds * w.back();
  const double span = start_.back() - start_[kWarmupFrames];
  if (s.frames > 1 && span > 0.0) s.fps = (s.frames - 1) / span;
  // slide a second over the starts: [start_[i], start_[i] + 1) holds frames i .. j-1
  int worst = -1;
  for (std::size_t i = kWarmupFrames, j = i; i < start_.size(); ++i) {
    const double until = start_[i] + 1.0;
    if (until > start_.back()) break;
    while (j < start_.size() && start_[j] < until) ++j;
    const int n = static_cast<int>(j - i);
    if (worst < 0 || n < worst) worst = n;
  }
  s.worst_second_frames = std::max(worst, 0);
  return s;
}

}  // namespace marionette::app
