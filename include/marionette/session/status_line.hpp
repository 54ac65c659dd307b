// StatusLine: the posing session's one line of feedback, shared by its parts. A failure (status)
// and a success (info) replace each other, so the panel shows one line, which fades out a few
// seconds after it was set (the text stays, for the state file). And the number formats the
// parts' messages use.
#pragma once

#include <string>
#include <utility>

namespace marionette {

class StatusLine {
 public:
  // A message shows fully for kShowSeconds, then fades out over kFadeSeconds.
  static constexpr double kShowSeconds = 4.0;
  static constexpr double kFadeSeconds = 1.0;

  // The last failure as one line, or "".
  const std::string& status() const { return status_; }
  // The last success message, or "".
  const std::string& info() const { return info_; }
  // A success: replaces info() and clears status().
  void note(std::string message);
  // A failure: replaces status() and clears info().
  void fail(std::string message);
  // A failure that leaves info() as it is (a character that did not load).
  void set_status(std::string message) {
    status_ = std::move(message);
    age_ = 0.0;
  }
  void clear();
  // Seconds since the line was last set or cleared.
  double age() const { return age_; }
  void advance(double seconds);
  // How much of the line shows: 1 while fresh, down to 0 at kShowSeconds + kFadeSeconds.
  double opacity() const;

 private:
  std::string status_;
  std::string info_;
  double age_ = 0.0;
};

// "1.25 s": seconds in a message.
std::string format_seconds(double seconds);
// "0.125 m": metres in a message.
std::string format_metres(double metres);

}  // namespace marionette
