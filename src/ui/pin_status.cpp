// The panel's pins line (pin_status.hpp).
#include "marionette/ui/pin_status.hpp"

#include <cstdio>

namespace marionette::render {
namespace {

constexpr double kMetresToMillimetres = 1000.0;

}  // namespace

std::string pin_status_line(const PosingSession& session) {
  const int count = static_cast<int>(session.pins().size());
  if (count == 0) return "0";
  // forward mode: the animation poses the character, the pins wait for inverse mode
  if (session.mode() == PoseMode::kForward) return std::to_string(count) + "   (used in IK mode)";
  char text[64];
  std::snprintf(text, sizeof text, "%d   error %.2f mm", count,
                session.residual() * kMetresToMillimetres);
  return text;
}

}  // namespace marionette::render
