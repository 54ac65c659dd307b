// The panel's pins lines (pin_status.hpp).
#include "marionette/ui/pin_status.hpp"

#include <cstdio>

#include "marionette/kinematics/pin_diagnosis.hpp"

namespace marionette::render {
namespace {

constexpr double kMetresToMillimetres = 1000.0;

}  // namespace

std::string pin_status_line(const PosingSession& session) {
  const std::vector<Pin>& pins = session.pins();
  const int count = static_cast<int>(pins.size());
  if (count == 0) return "0";
  // forward mode: the animation poses the character, the pins wait for inverse mode
  if (session.mode() == PoseMode::kForward) return std::to_string(count) + "   (used in IK mode)";
  int held = 0;
  for (const Pin& pin : pins) held += pin.held ? 1 : 0;
  return std::to_string(count) + " (" + std::to_string(held) + " held)";
}

std::string pin_error_line(const PosingSession& session) {
  if (session.mode() != PoseMode::kInverse) return "";
  const std::vector<Pin>& pins = session.pins();
  int worst = -1;
  double worst_error = PosingSession::kPinShownError;
  for (int i = 0; i < static_cast<int>(pins.size()); ++i) {
    const double e = norm(session.reached(i) - pins[static_cast<std::size_t>(i)].target);
    if (e > worst_error) worst_error = e, worst = i;
  }
  if (worst < 0) return "";
  const char* why = pin_miss_text(session.pin_miss(worst));
  char text[160];
  std::snprintf(text, sizeof text, "pin %d off by %.1f mm%s%s", worst + 1,
                worst_error * kMetresToMillimetres, *why ? ": " : "", why);
  return text;
}

}  // namespace marionette::render
