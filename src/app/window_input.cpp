// The posing window's input: GLFW's callbacks, each turned into PosingSession calls. Keys: the
// arrows steer and change speed (held, they repeat); Ctrl+S / Ctrl+O save and load the clip,
// Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y undo and redo; every other key acts once per press (M mirrors
// left onto right, Shift+M right onto left; Delete removes the selected pin; Tab hides the UI;
// F or Home frames the character). Mouse: presses (with Shift, Ctrl and Alt), releases, moves,
// leaving the window and the wheel, in framebuffer pixels.
#define GLFW_INCLUDE_NONE  // GL comes from glad (gl.hpp)
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <algorithm>

#include "window_input.hpp"

namespace marionette::app {
namespace {

WindowState& state_of(GLFWwindow* w) {
  return *static_cast<WindowState*>(glfwGetWindowUserPointer(w));
}

void on_key(GLFWwindow* w, int key, int, int action, int mods) {
  if (action == GLFW_RELEASE || ImGui::GetIO().WantCaptureKeyboard) return;
  WindowState& s = state_of(w);
  PosingSession& session = *s.session;
  // held arrows repeat; every other key acts once per press
  switch (key) {
    case GLFW_KEY_LEFT:
      session.steer(+1);
      return;
    case GLFW_KEY_RIGHT:
      session.steer(-1);
      return;
    case GLFW_KEY_UP:
      session.change_speed(+1);
      return;
    case GLFW_KEY_DOWN:
      session.change_speed(-1);
      return;
    default:
      break;
  }
  if (action != GLFW_PRESS) return;
  if ((mods & GLFW_MOD_CONTROL) != 0) {
    // Ctrl: the clip file, the glTF export and undo; no plain key acts with Ctrl held
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    Result<void> done;
    if (key == GLFW_KEY_S)
      done = session.save_clip();
    else if (key == GLFW_KEY_O)
      done = session.load_clip();
    else if (key == GLFW_KEY_E)
      done = session.export_gltf();
    else if (key == GLFW_KEY_Z && !shift)
      session.undo();
    else if ((key == GLFW_KEY_Z && shift) || key == GLFW_KEY_Y)
      session.redo();
    (void)done;  // the panel shows how it went
    return;
  }
  if (key == GLFW_KEY_K) {
    session.store_key();
  } else if (key == GLFW_KEY_P) {
    session.toggle_playback();
  } else if (key == GLFW_KEY_V) {
    session.toggle_recording();
  } else if (key == GLFW_KEY_B) {
    session.toggle_balance();
  } else if (key == GLFW_KEY_G) {
    Result<void> walking = session.toggle_walking();
    (void)walking;  // the status line says why not
  } else if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) {
    if (session.select_bundled(key - GLFW_KEY_0))
      glfwSetWindowTitle(w, window_title(session).c_str());
  } else if (key >= GLFW_KEY_KP_1 && key <= GLFW_KEY_KP_9) {
    if (session.select_bundled(key - GLFW_KEY_KP_0))
      glfwSetWindowTitle(w, window_title(session).c_str());
  } else if (key == GLFW_KEY_SPACE) {
    session.toggle_mode();
  } else if (key == GLFW_KEY_R) {
    session.reset_pose();
  } else if (key == GLFW_KEY_C) {
    session.clear_pins();
  } else if (key == GLFW_KEY_L) {
    session.plant_feet();  // the status line says why not (L: land the feet)
  } else if (key == GLFW_KEY_T) {
    session.toggle_pin_kind(session.pin_for_toggle());
  } else if (key == GLFW_KEY_S) {
    session.toggle_skin();  // the status line says why not, if the character has no skin
  } else if (key == GLFW_KEY_H) {
    session.toggle_help();
  } else if (key == GLFW_KEY_TAB) {
    session.toggle_ui();
  } else if (key == GLFW_KEY_F || key == GLFW_KEY_HOME) {
    session.frame_model();
  } else if (key == GLFW_KEY_DELETE || key == GLFW_KEY_BACKSPACE) {
    session.remove_selected_pin();
  } else if (key == GLFW_KEY_M) {
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    Result<void> mirrored =
        session.mirror(shift ? MirrorDirection::kRightToLeft : MirrorDirection::kLeftToRight);
    (void)mirrored;  // the status line says why not
  } else if (key == GLFW_KEY_ESCAPE) {
    glfwSetWindowShouldClose(w, GLFW_TRUE);
  }
}

void on_mouse_button(GLFWwindow* w, int button, int action, int mods) {
  WindowState& s = state_of(w);
  MouseButton b;
  if (button == GLFW_MOUSE_BUTTON_LEFT)
    b = MouseButton::kLeft;
  else if (button == GLFW_MOUSE_BUTTON_RIGHT)
    b = MouseButton::kRight;
  else if (button == GLFW_MOUSE_BUTTON_MIDDLE)
    b = MouseButton::kMiddle;
  else
    return;
  // where the cursor was when the button went down, as the cursor events so far say: after a long
  // frame the queued moves, press and drag arrive together, and asking GLFW for the position
  // now would give where the drag ended
  if (!s.cursor_known) {
    double x = 0, y = 0;
    glfwGetCursorPos(w, &x, &y);
    s.cursor = s.to_pixels(x, y);
    s.cursor_known = true;
  }
  if (action == GLFW_PRESS) {
    if (!ImGui::GetIO().WantCaptureMouse)
      s.session->mouse_down(b, s.cursor,
                            Modifiers{(mods & GLFW_MOD_SHIFT) != 0, (mods & GLFW_MOD_CONTROL) != 0,
                                      (mods & GLFW_MOD_ALT) != 0});
  } else if (action == GLFW_RELEASE) {
    s.session->mouse_up(b, s.cursor);  // always: a gesture never stays stuck
  }
}

void on_cursor_pos(GLFWwindow* w, double x, double y) {
  WindowState& s = state_of(w);
  s.cursor = s.to_pixels(x, y);
  s.cursor_known = true;
  s.session->mouse_move(s.cursor);
}

void on_cursor_enter(GLFWwindow* w, int entered) {
  if (!entered) state_of(w).session->mouse_leave();
}

void on_scroll(GLFWwindow* w, double, double dy) {
  if (!ImGui::GetIO().WantCaptureMouse) state_of(w).session->scroll(dy);
}

}  // namespace

Vec2 WindowState::to_pixels(double x, double y) const {
  int ww = 1, wh = 1, fw = 1, fh = 1;
  glfwGetWindowSize(window, &ww, &wh);
  glfwGetFramebufferSize(window, &fw, &fh);
  return {x * fw / std::max(ww, 1), y * fh / std::max(wh, 1)};
}

std::string window_title(const PosingSession& session) {
  return "Marionette - " + session.skeleton().name();
}

void install_input_callbacks(GLFWwindow* window, WindowState& state) {
  glfwSetWindowUserPointer(window, &state);
  glfwSetKeyCallback(window, on_key);
  glfwSetMouseButtonCallback(window, on_mouse_button);
  glfwSetCursorPosCallback(window, on_cursor_pos);
  glfwSetCursorEnterCallback(window, on_cursor_enter);
  glfwSetScrollCallback(window, on_scroll);
}

}  // namespace marionette::app
