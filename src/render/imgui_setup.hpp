// Dear ImGui set up the same way for the window and the headless renderer, so `render --ui`
// draws the panel exactly as the window does.
#pragma once

#include <imgui.h>

namespace marionette::render {

// Creates and makes current an ImGui context with Marionette's style: no imgui.ini, the built-in
// font, dark theme with rounded corners.
ImGuiContext* create_imgui_context();

// Initialises the OpenGL 3 backend (compiled against glad) for the current GL context; false if it
// failed.
bool init_imgui_gl();
void shutdown_imgui_gl();
// Draws the ImGui frame just rendered (after ImGui::Render) into the bound framebuffer.
void draw_imgui_gl();
// Starts a backend frame (before ImGui::NewFrame).
void new_imgui_gl_frame();

}  // namespace marionette::render
