#include "imgui_setup.hpp"

#include <imgui_impl_opengl3.h>

#include <cstdint>

#include "gl.hpp"

namespace marionette::render {

ImGuiContext* create_imgui_context() {
  ImGuiContext* context = ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini in the user's directory
  io.LogFilename = nullptr;
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  style.WindowRounding = 6.0f;
  style.FrameRounding = 3.0f;
  style.GrabRounding = 3.0f;
  style.WindowBorderSize = 0.0f;
  // lines anti-aliased by geometry, not by texels read between those of the font atlas (it is
  // sampled nearest: new_imgui_gl_frame)
  style.AntiAliasedLinesUseTex = false;
  style.WindowPadding = ImVec2(10, 8);
  style.ItemSpacing = ImVec2(8, 5);
  style.Colors[ImGuiCol_WindowBg] = ImVec4(0.07f, 0.08f, 0.10f, 0.80f);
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

void draw_imgui_gl() {
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
}

}  // namespace marionette::render
