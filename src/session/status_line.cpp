// The session's status line and the number formats of its messages.
#include "marionette/session/status_line.hpp"

#include <cstdio>

namespace marionette {

void StatusLine::note(std::string message) {
  info_ = std::move(message);
  status_.clear();
}

void StatusLine::fail(std::string message) {
  status_ = std::move(message);
  info_.clear();
}

void StatusLine::clear() {
  status_.clear();
  info_.clear();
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
