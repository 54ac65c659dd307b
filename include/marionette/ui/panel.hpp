// The posing window's panel (Dear ImGui), a fixed-width column at the top left: the essentials
// always (the character, the mode, the pins, the selected pin or joint with its sliders, the last
// message while it fades), the rest in sections collapsed until opened (timeline; pose, view and
// settings; solver, balance, walking; characters; keys and mouse). Built between
// ImGui::NewFrame() and ImGui::Render(); its widgets change the session directly, and it tells the
// session where it is (PosingSession::set_panel), so the camera frames the character beside it.
// Tab (PosingSession::toggle_ui) hides it.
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

// Where the panel sits: this many pixels from the window's top-left corner, and this wide (fixed,
// so the free part of the window beside it does not change with what it says: text wraps); its
// height follows its content.
inline constexpr float kPanelMargin = 10.0f;
inline constexpr float kPanelWidth = 236.0f;

// The key and mouse reference of the panel's "Keys and mouse" section (README.md's tables).
extern const char* const kKeyHelp;
inline constexpr int kMouseHelpLines = 6;
extern const char* const kMouseHelp[kMouseHelpLines];

// Builds the panel's window and tells the session its rectangle; returns it (empty while the UI
// is hidden, or while ImGui keeps it hidden on the frame it first measures it), for
// draw_imgui_gl.
PanelRect build_panel(PosingSession& session, const PanelStats& stats);

// The panel's rectangle in the viewport's (framebuffer) pixels, top-left origin.
PixelRect panel_in_viewport(const PanelRect& panel);

}  // namespace marionette::render
