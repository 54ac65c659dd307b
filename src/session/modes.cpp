#include "marionette/session/modes.hpp"

namespace marionette {

const char* balance_mode_name(BalanceMode mode) {
  switch (mode) {
    case BalanceMode::kFixed:
      return "fixed";
    case BalanceMode::kSupport:
      return "support";
    case BalanceMode::kOff:
      break;
  }
  return "off";
}

const char* pose_mode_name(PoseMode mode) {
  return mode == PoseMode::kForward ? "fk" : "ik";
}

bool parse_pose_mode(std::string_view text, PoseMode& out) {
  if (text == "fk") {
    out = PoseMode::kForward;
  } else if (text == "ik") {
    out = PoseMode::kInverse;
  } else {
    return false;
  }
  return true;
}

}  // namespace marionette
