// The posing window's panel (Dear ImGui): the character, the mode, damping delta, pins, frame
// time, the number keys' characters, messages, and the keys. Built between ImGui::NewFrame() and
// ImGui::Render(); its sliders and checkbox change the session directly.
#pragma once

#include "marionette/render/imgui_setup.hpp"
#include "marionette/session/posing_session.hpp"

namespace marionette::render {

struct PanelStats {
  bool measured = false;  // false: no frame time to show (a single headless frame)
  double frame_ms = 0.0;  // mean work time per frame (input, update, draw), milliseconds
  double ik_ms = 0.0;     // of which the update: IK steps or the animation
  double draw_ms = 0.0;   // and the drawing (scene and panel)
  double fps = 0.0;       // frames shown per second

  // How often the shown figures are refreshed: often enough to follow, seldom enough to read.
  static constexpr double kRefreshSeconds = 0.25;
};

// The one-line key reference shown at the bottom of the panel.
extern const char* const kKeyHelp;

// Builds the panel's window; returns its rectangle (empty while ImGui keeps it hidden, on the
// frame it first measures it), for draw_imgui_gl.
PanelRect build_panel(PosingSession& session, const PanelStats& stats);

}  // namespace marionette::render
