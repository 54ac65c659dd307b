// The posing session's modes and buttons, named apart from the session so that demo scripts and
// the command line can speak of them without it.
#pragma once

#include <string_view>

namespace marionette {

enum class PoseMode { kForward, kInverse };

// "fk" / "ik".
const char* pose_mode_name(PoseMode mode);
// Parses "fk" / "ik"; false if neither.
bool parse_pose_mode(std::string_view text, PoseMode& out);

enum class MouseButton { kLeft, kRight, kMiddle };

// Balance (B): off, the COM's floor projection held where it was when switched on, or kept inside
// the support polygon of the pins on the floor (balance.hpp).
enum class BalanceMode { kOff, kFixed, kSupport };
// "off" / "fixed" / "support".
const char* balance_mode_name(BalanceMode mode);

}  // namespace marionette
