#include "marionette/ui/panel.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // GetCurrentWindowRead: whether the panel is shown this frame

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "marionette/kinematics/solvers.hpp"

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
const ImU32 kTimelineBack = IM_COL32(38, 42, 50, 230);
const ImU32 kTimelineTick = IM_COL32(110, 116, 128, 255);
const ImU32 kKeyColor = IM_COL32(240, 205, 110, 255);
const ImU32 kSelectedKeyColor = IM_COL32(255, 120, 80, 255);
const ImU32 kPlayheadColor = IM_COL32(120, 200, 255, 255);
constexpr float kTimelineWidth = 280.0f;     // pixels
constexpr float kTimelineHeight = 30.0f;     // pixels
constexpr float kKeyHalfSize = 5.0f;         // pixels, half the diamond's diagonal
constexpr float kKeyGrabPixels = 7.0f;       // a press this close to a key grabs it
constexpr float kTimelinePad = 8.0f;         // pixels between the ends and times 0 and span
constexpr double kMinTimelineSpan = 2.0;     // seconds shown at least
constexpr double kTimelineMargin = 1.15;     // the span shown beyond the last key or playhead
constexpr float kWeightListHeight = 140.0f;  // pixels before the joint weights scroll
constexpr float kWeightSliderWidth = 110.0f;
constexpr float kTimeFieldWidth = 56.0f;  // pixels, the key step's and key time's fields

// The pins: how many, how many held; the largest error above PosingSession::kPinShownError and
// why (pin_diagnosis.hpp); the feet's button for a standing character.
void pins_line(PosingSession& session) {
  const std::vector<Pin>& pins = session.pins();
  int held = 0;
  for (const Pin& pin : pins) held += pin.held ? 1 : 0;
  ImGui::TextUnformatted("Pins");
  ImGui::SameLine(kLabelColumn);
  ImGui::Text("%d (%d held)", static_cast<int>(pins.size()), held);
  if (session.standing() && !session.walking()) {
    ImGui::SameLine();
    if (ImGui::SmallButton("Plant feet (F)")) session.plant_feet();
  }
  // the pin furthest from its target, if it misses by more than the shown error, and why
  int worst = -1;
  double worst_error = PosingSession::kPinShownError;
  for (int i = 0; i < static_cast<int>(pins.size()); ++i) {
    const double e = norm(session.reached(i) - pins[static_cast<std::size_t>(i)].target);
    if (e > worst_error) worst_error = e, worst = i;
  }
  if (worst < 0 || session.mode() != PoseMode::kInverse) return;
  const char* why = pin_miss_text(session.pin_miss(worst));
  ImGui::TextColored(kErrorColor, "  pin %d off by %.1f mm%s%s", worst + 1,
                     static_cast<float>(worst_error) * kMetresToMillimetres, *why ? ": " : "", why);
}

// The timeline: keys as diamonds, the playhead as a line. A press on a key selects it and a drag
// moves it (one undoable edit); a press elsewhere scrubs.
void timeline(PosingSession& session) {
  // what the mouse is doing to the timeline, across frames (there is one panel)
  static int dragged_key = -1;
  static bool scrubbing = false;
  static double span_while_held = 0.0;
  const Clip& clip = session.clip();
  double span = std::max(
      {kMinTimelineSpan, clip.end_time() * kTimelineMargin, session.playhead() * kTimelineMargin});
  if (dragged_key >= 0 || scrubbing) span = span_while_held;  // no zooming under the cursor

  ImDrawList* draw = ImGui::GetWindowDrawList();
  const ImVec2 origin = ImGui::GetCursorScreenPos();
  const ImVec2 size(kTimelineWidth, kTimelineHeight);
  ImGui::InvisibleButton("timeline", size);
  const bool hovered = ImGui::IsItemHovered();
  const bool active = ImGui::IsItemActive();
  // time 0 and the span's end sit a key's width inside the ends, so end keys show whole
  const float left = origin.x + kTimelinePad, width = size.x - 2.0f * kTimelinePad;
  auto x_of = [&](double t) { return left + static_cast<float>(t / span) * width; };
  auto t_of = [&](float x) { return std::clamp(double(x - left) / width, 0.0, 1.0) * span; };
  const float mid = origin.y + 0.5f * size.y;

  // the mouse
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  if (ImGui::IsItemActivated()) {
    span_while_held = span;
    int nearest = -1;
    float best = kKeyGrabPixels;
    for (int i = 0; i < static_cast<int>(clip.keys.size()); ++i) {
      const float d = std::abs(x_of(clip.keys[i].time) - mouse.x);
      if (d <= best) {
        best = d;
        nearest = i;
      }
    }
    if (nearest >= 0) {
      session.select_key(nearest);
      session.begin_edit();  // the whole drag is one edit
      dragged_key = nearest;
    } else {
      scrubbing = true;
    }
  }
  if (active && dragged_key >= 0 && ImGui::IsMouseDragging(ImGuiMouseButton_Left, 1.0f)) {
    const double t = std::round(t_of(mouse.x) * 100.0) / 100.0;  // to the hundredth of a second
    if (session.move_key(dragged_key, t)) dragged_key = session.selected_key();
  } else if (active && scrubbing) {
    session.set_playhead(t_of(mouse.x));
  }
  if (!active) {
    if (dragged_key >= 0) session.end_edit();
    dragged_key = -1;
    scrubbing = false;
  }

  // the drawing: back, second ticks, keys, playhead
  draw->AddRectFilled(origin, ImVec2(origin.x + size.x, origin.y + size.y), kTimelineBack, 3.0f);
  const double tick = span > 20.0 ? 5.0 : 1.0;
  for (double t = 0.0; t <= span; t += tick) {
    const float x = x_of(t);
    draw->AddLine(ImVec2(x, origin.y + size.y - 7.0f), ImVec2(x, origin.y + size.y), kTimelineTick);
  }
  for (int i = 0; i < static_cast<int>(clip.keys.size()); ++i) {
    const float x = x_of(clip.keys[i].time);
    const float h = kKeyHalfSize + (i == session.selected_key() ? 1.5f : 0.0f);
    draw->AddQuadFilled(ImVec2(x, mid - h), ImVec2(x + h, mid), ImVec2(x, mid + h),
                        ImVec2(x - h, mid),
                        i == session.selected_key() ? kSelectedKeyColor : kKeyColor);
  }
  const float px = x_of(session.playhead());
  draw->AddLine(ImVec2(px, origin.y), ImVec2(px, origin.y + size.y), kPlayheadColor, 2.0f);
  if (hovered && dragged_key < 0 && !scrubbing)
    ImGui::SetTooltip("%.2f s: click a key to select, drag it to move; click elsewhere to scrub",
                      t_of(mouse.x));
}

void timeline_section(PosingSession& session) {
  timeline(session);
  const Clip& clip = session.clip();
  if (ImGui::SmallButton(session.playing() ? "Pause (P)" : "Play (P)")) session.toggle_playback();
  ImGui::SameLine();
  if (ImGui::SmallButton("Key (K)")) session.store_key();
  ImGui::SameLine();
  ImGui::Text("%.2f s, %d keys", session.playhead(), static_cast<int>(clip.keys.size()));
  // the key step, and the selected key's time, on one line
  ImGui::PushItemWidth(kTimeFieldWidth);
  float step = static_cast<float>(session.key_step());
  if (ImGui::DragFloat("step", &step, 0.05f, static_cast<float>(PosingSession::kMinKeyStep),
                       static_cast<float>(PosingSession::kMaxKeyStep), "%.2f s"))
    session.set_key_step(step);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("how far K moves the playhead on");
  const int selected = session.selected_key();
  if (selected >= 0 && selected < static_cast<int>(clip.keys.size())) {
    ImGui::SameLine();
    float t = static_cast<float>(clip.keys[selected].time);
    char label[32];
    std::snprintf(label, sizeof label, "key %d at", selected + 1);
    const bool changed = ImGui::DragFloat(label, &t, 0.01f, 0.0f,
                                          static_cast<float>(PosingSession::kMaxKeyTime), "%.2f s");
    if (ImGui::IsItemActivated()) session.begin_edit();  // a whole drag of the field: one edit
    if (changed) {
      Result<void> moved = session.move_key(selected, std::round(double(t) * 100.0) / 100.0);
      (void)moved;  // status() says why not
    }
    if (ImGui::IsItemDeactivated()) session.end_edit();
    ImGui::SameLine();
    if (ImGui::SmallButton("Re-pose")) session.repose_key(selected);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("overwrite the key with the current pose");
    ImGui::SameLine();
    if (ImGui::SmallButton("Del")) session.delete_key(selected);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("delete the key");
  }
  ImGui::PopItemWidth();
  // the clip file
  if (ImGui::SmallButton("Save")) {
    Result<void> saved = session.save_clip();
    (void)saved;  // the panel's message line says how it went
  }
  ImGui::SameLine();
  if (ImGui::SmallButton("Load")) {
    Result<void> loaded = session.load_clip();
    (void)loaded;
  }
  ImGui::SameLine();
  // the file's name (a long path would widen the panel); the whole path on hover
  ImGui::Text("%s%s", session.clip_path().filename().string().c_str(),
              session.clip_modified() ? " (modified)" : "");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", session.clip_path().string().c_str());
  if (session.recovery_offered()) {
    if (ImGui::SmallButton("Restore autosave")) {
      Result<void> restored = session.restore_recovery();
      (void)restored;
    }
    ImGui::SameLine();
    if (ImGui::SmallButton("Discard it")) session.discard_recovery();
  }
}

void solver_section(PosingSession& session) {
  // the solver
  ImGui::PushItemWidth(kSliderWidth);
  if (ImGui::BeginCombo("solver", session.solver_name().c_str())) {
    for (std::string_view name : solver_names()) {
      const std::string n(name);
      if (ImGui::Selectable(n.c_str(), n == session.solver_name())) {
        Result<void> chosen = session.set_solver(n);
        (void)chosen;  // status() says why not
      }
    }
    ImGui::EndCombo();
  }
  ImGui::PopItemWidth();
  ImGui::SameLine();
  bool pull = session.rest_pull();
  if (ImGui::Checkbox("rest pull", &pull)) session.set_rest_pull(pull);
  // balance
  int balance = static_cast<int>(session.balance());
  ImGui::TextUnformatted("balance (B)");
  ImGui::SameLine();
  bool changed = ImGui::RadioButton("off", &balance, static_cast<int>(BalanceMode::kOff));
  ImGui::SameLine();
  changed |= ImGui::RadioButton("COM", &balance, static_cast<int>(BalanceMode::kFixed));
  ImGui::SameLine();
  changed |= ImGui::RadioButton("support", &balance, static_cast<int>(BalanceMode::kSupport));
  if (changed) session.set_balance(static_cast<BalanceMode>(balance));
  // walking
  if (ImGui::SmallButton(session.walking() ? "Stop walking (G)" : "Walk (G)")) {
    Result<void> toggled = session.toggle_walking();
    (void)toggled;  // status() says why not
  }
  if (session.walking()) {
    ImGui::SameLine();
    ImGui::Text("%.2f m/s, turn %.2f/s, %.1f m", session.walk_speed(), session.walk_turn_rate(),
                session.walk_distance());
  }
  const std::string limits = session.solver_limitations();
  if (!limits.empty()) {
    ImGui::PushTextWrapPos(kMessageWidth);
    ImGui::TextColored(kNoteColor, "%s", limits.c_str());
    ImGui::PopTextWrapPos();
  }
  // per-joint weights (heavier moves less)
  if (ImGui::TreeNode("joint weights")) {
    const Skeleton& s = session.skeleton();
    ImGui::BeginChild("weights", ImVec2(kTimelineWidth, kWeightListHeight), false);
    ImGui::PushItemWidth(kWeightSliderWidth);
    for (int k = 0; k < s.dof_count(); ++k) {
      float w = static_cast<float>(session.joint_weights()[k]);
      const std::string name = s.dof_name(k);
      if (ImGui::SliderFloat(name.c_str(), &w, static_cast<float>(PosingSession::kMinJointWeight),
                             static_cast<float>(PosingSession::kMaxJointWeight), "%.2f",
                             ImGuiSliderFlags_Logarithmic))
        session.set_joint_weight(k, w);
    }
    ImGui::PopItemWidth();
    ImGui::EndChild();
    ImGui::TreePop();
  }
}

}  // namespace

const char* const kKeyHelp =
    "1-9 model  Space FK/IK  R reset  C clear pins\n"
    "F plant feet  T pin held/pulled (blue/red)\n"
    "K key  P play  Ctrl+S/O save/load  V record\n"
    "Ctrl+Z undo  Ctrl+Shift+Z redo  B balance\n"
    "G walk  arrows steer  S skin  H help  Esc quit";

PanelRect build_panel(PosingSession& session, const PanelStats& stats) {
  ImGui::SetNextWindowPos(ImVec2(kPanelMargin, kPanelMargin), ImGuiCond_Always);
  // never taller than the window: what does not fit scrolls (the wheel over the panel)
  ImGui::SetNextWindowSizeConstraints(
      ImVec2(0.0f, 0.0f),
      ImVec2(ImGui::GetIO().DisplaySize.x, ImGui::GetIO().DisplaySize.y - 2.0f * kPanelMargin));
  const ImGuiWindowFlags flags =
      ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
      ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
      ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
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
  pins_line(session);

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
  if (session.recording()) {
    ImGui::SameLine();
    ImGui::TextColored(kErrorColor, "REC %d", session.recorded_frames());
  }

  if (stats.measured)
    ImGui::Text("frame %.1f ms (IK %.2f, draw %.1f), %.0f fps", stats.frame_ms, stats.ik_ms,
                stats.draw_ms, stats.fps);
  else
    ImGui::TextDisabled("frame time: not measured");

  // the animator's timeline, and the solver's settings
  if (ImGui::CollapsingHeader("Timeline", ImGuiTreeNodeFlags_DefaultOpen))
    timeline_section(session);
  if (ImGui::CollapsingHeader("Solver, balance, walking")) solver_section(session);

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
  if (!session.info().empty()) ImGui::TextColored(kNoteColor, "%s", session.info().c_str());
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
    ImGui::TextDisabled("K: key at the playhead, which moves on");
    ImGui::TextDisabled("timeline: click a key to select it and");
    ImGui::TextDisabled("  pose it, drag it to move; click to scrub");
    ImGui::TextDisabled("V: PNG frames  B: COM over the feet");
    ImGui::TextDisabled("G: walk (bug, humanoid), arrows steer");
  }
  PanelRect rect;
  if (!ImGui::GetCurrentWindowRead()->Hidden) {
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    rect = {pos.x, pos.y, size.x, size.y};
  }
  ImGui::End();
  return rect;
}

}  // namespace marionette::render
