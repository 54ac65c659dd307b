// The panel's pins line: how many pins there are and, where it means something, their error. One
// function, so the pins' owners (held and pulled pins, issue 18) change its text in one place.
#pragma once

#include <string>

#include "marionette/session/posing_session.hpp"

namespace marionette::render {

// The text after "Pins" in the panel: the count, and in inverse mode the largest pin error in
// millimetres; in forward mode the pins are neither shown nor solved, so no error is shown.
std::string pin_status_line(const PosingSession& session);

}  // namespace marionette::render
