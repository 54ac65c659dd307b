#include "panel.hpp"

#include <imgui.h>

#include <cstdio>
#include <filesystem>

namespace marionette::render {
namespace {

const ImVec4 kTitleColor(1.0f, 0.86f, 0.45f, 1.0f);
const ImVec4 kForwardColor(0.55f, 0.80f, 1.0f, 1.0f);
const ImVec4 kInverseColor(1.0f, 0.62f, 0.42f, 1.0f);
const ImVec4 kErrorColor(1.0f, 0.45f, 0.40f, 1.0f);
const ImVec4 kNoteColor(0.70f, 0.72f, 0.76f, 1.0f);
constexpr float kPanelMargin = 10.0f;  // pixels from the window's corner
constexpr float kSliderWidth = 120.0f;
constexpr float kLabelColumn = 46.0f;  // pixels: where the values of "Mode" and "Pins" start
constexpr float kListColumn = 92.0f;   // pixels per column of the character list
constexpr int kListColumns = 3;
constexpr float kMessageWidth = 280.0f;  // pixels, where notes and errors wrap
constexpr float kMetresToMillimetres = 1000.0f;

}  // namespace

const char* const kKeyHelp = "1-9 model  Space FK/IK  R reset\nC clear pins  H help  Esc quit";

void build_panel(PosingSession& session, const PanelStats& stats) {
  ImGui::SetNextWindowPos(ImVec2(kPanelMargin, kPanelMargin), ImGuiCond_Always);
  const ImGuiWindowFlags flags = ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_AlwaysAutoResize |
                                 ImGuiWindowFlags_NoSavedSettings |
                                 ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav |
                                 ImGuiWindowFlags_NoMove;
  ImGui::Begin("Marionette", nullptr, flags);

  // the character
  const Model& model = session.model();
  ImGui::TextColored(kTitleColor, "%s", model.skeleton.name().c_str());
  const std::string file = std::filesystem::path(model.source).filename().string();
  ImGui::TextDisabled("%s, %d links, %d DOF", file.empty() ? "(built in)" : file.c_str(),
                      model.skeleton.link_count(), model.skeleton.dof_count());
  ImGui::Separator();

  // the mode
  const bool inverse = session.mode() == PoseMode::kInverse;
  ImGui::TextUnformatted("Mode");
  ImGui::SameLine(kLabelColumn);
  ImGui::TextColored(inverse ? kInverseColor : kForwardColor, "%s",
                     inverse ? "IK  drag the body to pose" : "FK  animation");
  ImGui::TextUnformatted("Pins");
  ImGui::SameLine(kLabelColumn);
  if (session.pins().empty())
    ImGui::TextUnformatted("0");
  else
    ImGui::Text("%d   error %.2f mm", static_cast<int>(session.pins().size()),
                static_cast<float>(session.residual()) * kMetresToMillimetres);

  // settings
  ImGui::PushItemWidth(kSliderWidth);
  float delta = static_cast<float>(session.damping());
  if (ImGui::SliderFloat("damping delta", &delta, static_cast<float>(PosingSession::kMinDamping),
                         static_cast<float>(PosingSession::kMaxDamping), "%.1e",
                         ImGuiSliderFlags_Logarithmic))
    session.set_damping(delta);
  int steps = session.ik_steps_per_frame();
  if (ImGui::SliderInt("IK steps / frame", &steps, PosingSession::kMinIkSteps,
                       PosingSession::kMaxIkSteps))
    session.set_ik_steps_per_frame(steps);
  ImGui::PopItemWidth();
  bool com = session.show_com();
  if (ImGui::Checkbox("centre of mass", &com)) session.set_show_com(com);

  if (stats.measured)
    ImGui::Text("frame %.2f ms, %.0f fps", stats.frame_ms, stats.fps);
  else
    ImGui::TextDisabled("frame time: not measured");

  // the number keys
  ImGui::Separator();
  const ModelList& list = session.model_list();
  int column = 0;
  for (const ModelListEntry& e : list.entries) {
    const bool current =
        std::filesystem::path(e.path).filename() == std::filesystem::path(model.source).filename();
    const std::string label =
        std::to_string(e.key) + " " + std::filesystem::path(e.file).stem().string();
    if (column > 0) ImGui::SameLine(kListColumn * static_cast<float>(column) + kPanelMargin);
    column = (column + 1) % kListColumns;
    if (current)
      ImGui::TextColored(kTitleColor, "%s", label.c_str());
    else
      ImGui::TextUnformatted(label.c_str());
  }
  // messages wrap rather than widen the panel
  ImGui::PushTextWrapPos(kMessageWidth);
  for (const std::string& note : list.notes) ImGui::TextColored(kNoteColor, "%s", note.c_str());
  for (const std::string& note : model.notes) ImGui::TextColored(kNoteColor, "%s", note.c_str());
  if (!session.status().empty()) ImGui::TextColored(kErrorColor, "%s", session.status().c_str());
  ImGui::PopTextWrapPos();

  // keys and mouse
  ImGui::Separator();
  ImGui::TextUnformatted(kKeyHelp);
  if (session.help_visible()) {
    ImGui::TextDisabled("right-drag: orbit    wheel: zoom");
    ImGui::TextDisabled("middle- or Shift-drag: pan");
    ImGui::TextDisabled("IK: click the body: add a pin");
    ImGui::TextDisabled("    drag: move its target");
    ImGui::TextDisabled("    click a pin: remove it");
  }
  ImGui::End();
}

}  // namespace marionette::render
