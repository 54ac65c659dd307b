// The posing window's input: GLFW's key, mouse button, cursor and scroll callbacks, each turned
// into PosingSession calls (the window's size reaches the session once a frame, in the main loop:
// window_command.cpp).
#pragma once

#include <string>

#include "marionette/numerics/math.hpp"
#include "marionette/session/posing_session.hpp"

struct GLFWwindow;

namespace marionette::app {

// What the GLFW callbacks reach through the window's user pointer.
struct WindowState {
  PosingSession* session = nullptr;
  GLFWwindow* window = nullptr;
  Vec2 cursor{0.0};           // framebuffer pixels, as of the last cursor event
  bool cursor_known = false;  // whether a cursor event (or a query) has set `cursor`

  // cursor position in framebuffer pixels (they differ from screen pixels on HiDPI displays)
  Vec2 to_pixels(double x, double y) const;
};

// The window's title: "Marionette - " and the character's name.
std::string window_title(const PosingSession& session);

// Makes `state` the window's user pointer and installs the input callbacks. Call it before Dear
// ImGui's GLFW backend is initialised, which chains to them; they leave to the panel the keys and
// the presses and wheel turns it takes (a release always reaches the session).
void install_input_callbacks(GLFWwindow* window, WindowState& state);

}  // namespace marionette::app
