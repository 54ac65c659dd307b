#include "marionette/render/imgui_setup.hpp"

#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "gl.hpp"

namespace marionette::render {
namespace {

// The panel's background, opaque: the look of the translucent one it replaced (80% of
// (0.07, 0.08, 0.10) over the scene's grey), whose blending cost a fifth of the panel's drawing.
constexpr float kPanelBackground[3] = {0.125f, 0.14f, 0.17f};

}  // namespace

ImGuiContext* create_imgui_context() {
  ImGuiContext* context = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the user's directory
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 0.0f;  // the background is a filled rectangle
  style.FrameRounding = 3.0f;
  style.GrabRounding = 3.0f;
  style.WindowBorderSize = 0.0f;
  // lines anti-aliased by geometry, not by texels read between those of the font atlas (it is
  // sampled nearest: new_imgui_gl_frame)
  style.AntiAliasedLinesUseTex = false;
  style.WindowPadding = ImVec2(10, 8);
  style.ItemSpacing = ImVec2(8, 5);
  style.Colors[ImGuiCol_WindowBg] = ImVec4(0.0f, 0.0f, 0.0f, 0.0f);  // ImGui draws none
  style.Colors[ImGuiCol_FrameBg] = ImVec4(0.20f, 0.22f, 0.27f, 0.90f);
  style.Colors[ImGuiCol_SliderGrab] = ImVec4(0.95f, 0.70f, 0.25f, 1.0f);
  style.Colors[ImGuiCol_SliderGrabActive] = ImVec4(1.0f, 0.83f, 0.26f, 1.0f);
  style.Colors[ImGuiCol_CheckMark] = ImVec4(1.0f, 0.83f, 0.26f, 1.0f);
  return context;
}

bool init_imgui_gl() {
  // the backend's shaders and the font atlas's texture now (it would make them on the first frame)
  if (!ImGui_ImplOpenGL3_Init("#version 330 core")) return false;
  if (!ImGui_ImplOpenGL3_CreateDeviceObjects()) {
    ImGui_ImplOpenGL3_Shutdown();
    return false;
  }
  // nearest texels: the panel's glyphs are drawn at their size on whole pixels, where nearest and
  // bilinear filtering read the same texel, and a software rasteriser pays four times for
  // bilinear on every pixel of the panel (its fills sample the atlas too)
  const auto font =
      static_cast<GLuint>(reinterpret_cast<std::uintptr_t>(ImGui::GetIO().Fonts->TexID));
  if (font == 0) {
    ImGui_ImplOpenGL3_Shutdown();
    return false;
  }
  GLint bound = 0;
  GL_CHECK(glGetIntegerv(GL_TEXTURE_BINDING_2D, &bound));
  GL_CHECK(glBindTexture(GL_TEXTURE_2D, font));
  GL_CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST));
  GL_CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST));
  GL_CHECK(glBindTexture(GL_TEXTURE_2D, static_cast<GLuint>(bound)));
  return true;
}

void shutdown_imgui_gl() {
  ImGui_ImplOpenGL3_Shutdown();
}

void new_imgui_gl_frame() {
  ImGui_ImplOpenGL3_NewFrame();
}

ScreenRect panel_pixels(const PanelRect& panel) {
  const ImDrawData* data = ImGui::GetDrawData();
  if (!data || panel.empty()) return {};
  // ImGui's pixels to the framebuffer's, bottom-up; whole pixels covering the rectangle
  const ImVec2 scale = data->FramebufferScale;
  const float fb_height = data->DisplaySize.y * scale.y;
  return {static_cast<int>(std::floor(panel.x * scale.x)),
          static_cast<int>(std::floor(fb_height - (panel.y + panel.height) * scale.y)),
          static_cast<int>(std::ceil((panel.x + panel.width) * scale.x)),
          static_cast<int>(std::ceil(fb_height - panel.y * scale.y))};
}

void draw_imgui_gl(const PanelRect& panel) {
  ImDrawData* data = ImGui::GetDrawData();
  if (!data) return;
  if (const ScreenRect r = panel_pixels(panel); !r.empty()) {
    GL_CHECK(glEnable(GL_SCISSOR_TEST));
    GL_CHECK(glScissor(r.x0, r.y0, r.x1 - r.x0, r.y1 - r.y0));
    GL_CHECK(glClearColor(kPanelBackground[0], kPanelBackground[1], kPanelBackground[2], 1.0f));
    GL_CHECK(glClear(GL_COLOR_BUFFER_BIT));
    GL_CHECK(glDisable(GL_SCISSOR_TEST));
  }
  ImGui_ImplOpenGL3_RenderDrawData(data);
}

}  // namespace marionette::render
