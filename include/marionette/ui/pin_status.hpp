// The panel's pins lines: how many pins there are and how many are held, and, where it means
// something, the pin that misses its target most and why. One place for their text, which the
// held and pulled pins (issue 18) and the panel (issue 19) both shape.
#pragma once

#include <string>

#include "marionette/session/posing_session.hpp"

namespace marionette::render {

// The text after "Pins" in the panel: the count and how many are held; in forward mode the pins
// are neither shown nor solved, which it says instead.
std::string pin_status_line(const PosingSession& session);

// The pin furthest from its target when it misses by more than PosingSession::kPinShownError in
// inverse mode, and why (pin_diagnosis.hpp): "pin 2 off by 31.4 mm: out of reach"; else "".
std::string pin_error_line(const PosingSession& session);

}  // namespace marionette::render
