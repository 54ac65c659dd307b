// Dear ImGui set up the same way for the window and the headless renderer, so `render --ui`
// draws the panel exactly as the window does.
#pragma once

#include <imgui.h>

#include "marionette/render/renderer.hpp"

namespace marionette::render {

// Creates and makes current an ImGui context with Marionette's style: no imgui.ini, the built-in
// font, dark theme with rounded widgets; windows have no background of ImGui's (draw_imgui_gl
// fills the panel's).
ImGuiContext* create_imgui_context();

// Initialises the OpenGL 3 backend (compiled against glad) for the current GL context; false if it
// failed.
bool init_imgui_gl();
void shutdown_imgui_gl();
// A rectangle of the display in ImGui's pixels (top-left origin); empty: nothing.
struct PanelRect {
  float x = 0.0f, y = 0.0f, width = 0.0f, height = 0.0f;
  bool empty() const { return width <= 0.0f || height <= 0.0f; }
};

// The pixels of the framebuffer (GL's, bottom-up) that draw_imgui_gl paints over opaquely: the
// panel's rectangle in whole pixels; empty before ImGui::Render or for an empty panel.
ScreenRect panel_pixels(const PanelRect& panel);

// Draws the ImGui frame just rendered (after ImGui::Render) into the bound framebuffer, the
// panel's window (build_panel's rectangle) on an opaque background filled here: a clear of a
// scissored rectangle costs a software rasteriser a fraction of ImGui's blended triangles.
void draw_imgui_gl(const PanelRect& panel);
// Starts a backend frame (before ImGui::NewFrame).
void new_imgui_gl_frame();

}  // namespace marionette::render
