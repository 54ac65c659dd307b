// The session's status line and the number formats of its messages.
#include "marionette/session/status_line.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace marionette {

void StatusLine::note(std::string message) {
  info_ = std::move(message);
  status_.clear();
  age_ = 0.0;
}

void StatusLine::fail(std::string message) {
  status_ = std::move(message);
  info_.clear();
  age_ = 0.0;
}

void StatusLine::clear() {
  status_.clear();
  info_.clear();
  age_ = 0.0;
}

void StatusLine::advance(double seconds) {
  if (std::isfinite(seconds) && seconds > 0.0) age_ += seconds;
}

double StatusLine::opacity() const {
  return std::clamp(1.0 - (age_ - kShowSeconds) / kFadeSeconds, 0.0, 1.0);
}

std::string format_seconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", seconds);
  return text;
}

std::string format_metres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f m", metres);
  return text;
}

}  // namespace marionette
