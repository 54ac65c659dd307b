#include "marionette/ui/panel.hpp"

#include <imgui.h>
#include <imgui_internal.h>  // GetCurrentWindowRead: whether the panel is shown this frame

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

#include "marionette/kinematics/solvers.hpp"
#include "marionette/ui/pin_status.hpp"
#include "marionette/view/joint_gizmo.hpp"

namespace marionette::render {
namespace {

const ImVec4 kTitleColor(1.0f, 0.86f, 0.45f, 1.0f);
const ImVec4 kForwardColor(0.55f, 0.80f, 1.0f, 1.0f);
const ImVec4 kInverseColor(1.0f, 0.62f, 0.42f, 1.0f);
const ImVec4 kErrorColor(1.0f, 0.45f, 0.40f, 1.0f);
const ImVec4 kNoteColor(0.70f, 0.72f, 0.76f, 1.0f);
const ImVec4 kSelectedColor(0.35f, 0.85f, 1.0f, 1.0f);
const ImVec4 kAtLimitColor(1.0f, 0.42f, 0.18f, 1.0f);
constexpr float kSliderWidth = 110.0f;
constexpr float kLabelColumn = 46.0f;  // pixels: where the values of "Mode" and "Pins" start
constexpr int kListColumns = 2;
constexpr float kRadiansToDegrees = static_cast<float>(180.0 / kPi);
// An unlimited DOF's slider spans this much either side of its value: degrees, or characteristic
// lengths for a slide.
constexpr float kUnlimitedDegrees = 180.0f;
constexpr float kUnlimitedLengths = 1.0f;
const ImU32 kTimelineBack = IM_COL32(38, 42, 50, 230);
const ImU32 kTimelineTick = IM_COL32(110, 116, 128, 255);
const ImU32 kKeyColor = IM_COL32(240, 205, 110, 255);
const ImU32 kSelectedKeyColor = IM_COL32(255, 120, 80, 255);
const ImU32 kPlayheadColor = IM_COL32(120, 200, 255, 255);
constexpr float kTimelineHeight = 30.0f;     // pixels
constexpr float kKeyHalfSize = 5.0f;         // pixels, half the diamond's diagonal
constexpr float kKeyGrabPixels = 7.0f;       // a press this close to a key grabs it
constexpr float kTimelinePad = 8.0f;         // pixels between the ends and times 0 and span
constexpr double kMinTimelineSpan = 2.0;     // seconds shown at least
constexpr double kTimelineMargin = 1.15;     // the span shown beyond the last key or playhead
constexpr float kWeightListHeight = 140.0f;  // pixels before the joint weights scroll
constexpr float kWeightSliderWidth = 100.0f;
constexpr float kTimeFieldWidth = 56.0f;  // pixels, the key step's and key time's fields

// The width left in the panel's row, pixels (text wraps and the timeline fills it).
float content_width() {
  return ImGui::GetContentRegionAvail().x;
}

// The pins (pin_status.hpp): how many, how many held, the worst miss and why; the feet's button
// for a standing character.
void pins_line(PosingSession& session) {
  ImGui::TextUnformatted("Pins");
  ImGui::SameLine(kLabelColumn);
  ImGui::TextUnformatted(pin_status_line(session).c_str());
  if (session.standing() && !session.walking() && session.mode() == PoseMode::kInverse) {
    ImGui::SameLine();
    if (ImGui::SmallButton("Plant feet (L)")) session.plant_feet();
  }
  const std::string error = pin_error_line(session);
  if (!error.empty()) ImGui::TextColored(kErrorColor, "  %s", error.c_str());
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
  const ImVec2 size(content_width(), kTimelineHeight);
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
  // the key step and the selected key's time, then that key's buttons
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
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kNoteColor, "%s", limits.c_str());
    ImGui::PopTextWrapPos();
  }
  // per-joint weights (heavier moves less)
  if (ImGui::TreeNode("joint weights")) {
    const Skeleton& s = session.skeleton();
    ImGui::BeginChild("weights", ImVec2(content_width(), kWeightListHeight), false);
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

// The character's name and file.
void title_lines(const PosingSession& session) {
  const Model& model = session.model();
  ImGui::TextColored(kTitleColor, "%s", model.skeleton.name().c_str());
  const std::string file = std::filesystem::path(model.source).filename().string();
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("%s, %d DOF", file.empty() ? "(built in)" : file.c_str(),
                      model.skeleton.dof_count());
  ImGui::PopTextWrapPos();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("%s: %d links", model.source.c_str(), model.skeleton.link_count());
}

// The mode and the pins (the line's text: pin_status.hpp), and the selected pin. Issue 18's pin
// kinds (held, pulled) belong in pin_lines, under the selected pin.
void mode_and_pins(PosingSession& session) {
  const bool inverse = session.mode() == PoseMode::kInverse;
  ImGui::TextUnformatted("Mode");
  ImGui::SameLine(kLabelColumn);
  ImGui::TextColored(inverse ? kInverseColor : kForwardColor, "%s",
                     inverse ? "IK  drag the body to pose" : "FK  animation");
  pins_line(session);
  if (session.recording()) {
    ImGui::SameLine();
    ImGui::TextColored(kErrorColor, "REC %d", session.recorded_frames());
  }
}

// The selected pin: which link it holds, and its removal.
void pin_lines(PosingSession& session) {
  const int pin = session.selected_pin();
  if (pin < 0 || session.mode() != PoseMode::kInverse) return;
  const Pin& p = session.pins()[static_cast<std::size_t>(pin)];
  ImGui::TextColored(kSelectedColor, "pin %d on %s", pin + 1,
                     session.skeleton().link(p.link).name.c_str());
  ImGui::SameLine();
  if (ImGui::SmallButton("Remove")) session.remove_selected_pin();
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("or Delete, or right-click the pin");
}

// The selected joint: its values as sliders within its limits (degrees, or metres for slides),
// each slider's drag one undoable edit.
void joint_section(PosingSession& session) {
  const int joint = session.selected_joint();
  if (joint < 0) return;
  const Skeleton& s = session.skeleton();
  const std::string header = "Joint " + s.joint_name(joint) + "###joint";
  if (!ImGui::CollapsingHeader(header.c_str(), ImGuiTreeNodeFlags_DefaultOpen)) return;
  ImGui::TextDisabled("%s, %d DOF", joint_type_name(s.joint_type(joint)), s.dof_count(joint));
  if (joint_at_limit(s, session.pose().q, joint)) {
    ImGui::SameLine();
    ImGui::TextColored(kAtLimitColor, "at a limit");
  }
  ImGui::PushItemWidth(content_width() - kLabelColumn);
  for (int k = s.dof_offset(joint); k < s.dof_offset(joint + 1); ++k) {
    const bool angle = s.dof_is_rotation(k);
    const float scale = angle ? kRadiansToDegrees : 1.0f;
    const float value = static_cast<float>(session.pose().q[static_cast<std::size_t>(k)]) * scale;
    const float span = angle ? kUnlimitedDegrees
                             : kUnlimitedLengths * static_cast<float>(s.characteristic_length());
    const float lo = s.has_limits(k) && std::isfinite(s.lower(k))
                         ? static_cast<float>(s.lower(k)) * scale
                         : value - span;
    const float hi = s.has_limits(k) && std::isfinite(s.upper(k))
                         ? static_cast<float>(s.upper(k)) * scale
                         : value + span;
    // "x", "y", "z" of a multi-DOF joint, else what the value is
    const std::string name = s.dof_name(k);
    const std::size_t dot_at = name.rfind('.');
    const std::string label = (dot_at != std::string::npos ? name.substr(dot_at + 1)
                               : angle                     ? std::string("angle")
                                                           : std::string("slide")) +
                              "##dof" + std::to_string(k);
    float v = value;
    const bool changed =
        ImGui::SliderFloat(label.c_str(), &v, lo, hi, angle ? "%.1f deg" : "%.3f m");
    if (ImGui::IsItemActivated()) session.begin_edit();  // a whole drag of the slider: one edit
    if (changed) session.set_dof(k, double(v) / scale);
    if (ImGui::IsItemDeactivated()) session.end_edit();
  }
  ImGui::PopItemWidth();
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("drag its ring to turn it, or its arc as a dial");
  ImGui::PopTextWrapPos();
}

// The last message, fading out a few seconds after it came (status_line.hpp).
void message_line(const PosingSession& session) {
  const double opacity = session.message_opacity();
  const bool failed = !session.status().empty();
  const std::string& text = failed ? session.status() : session.info();
  if (text.empty() || opacity <= 0.0) return;
  ImGui::PushStyleVar(ImGuiStyleVar_Alpha, static_cast<float>(opacity));
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextColored(failed ? kErrorColor : kNoteColor, "%s", text.c_str());
  ImGui::PopTextWrapPos();
  ImGui::PopStyleVar();
}

// The pose (mirror, reset, frame) and the view and solver settings, and the frame time.
void pose_and_view_section(PosingSession& session, const PanelStats& stats) {
  if (session.can_mirror()) {
    if (ImGui::SmallButton("Mirror L>R (M)")) (void)session.mirror(MirrorDirection::kLeftToRight);
    ImGui::SameLine();
    if (ImGui::SmallButton("R>L (Shift+M)")) (void)session.mirror(MirrorDirection::kRightToLeft);
  }
  if (ImGui::SmallButton("Reset (R)")) session.reset_pose();
  ImGui::SameLine();
  if (ImGui::SmallButton("Frame (F)")) session.frame_model();
  ImGui::SameLine();
  if (ImGui::SmallButton("Hide UI (Tab)")) session.toggle_ui();
  ImGui::PushItemWidth(kSliderWidth);
  float delta = static_cast<float>(session.damping());
  if (ImGui::SliderFloat("damping", &delta, static_cast<float>(PosingSession::kMinDamping),
                         static_cast<float>(PosingSession::kMaxDamping), "%.1e",
                         ImGuiSliderFlags_Logarithmic))
    session.set_damping(delta);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("the damping delta of the IK solver");
  int steps = session.ik_steps_per_frame();
  if (ImGui::SliderInt("IK steps", &steps, PosingSession::kMinIkSteps, PosingSession::kMaxIkSteps))
    session.set_ik_steps_per_frame(steps);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("IK steps per frame");
  ImGui::PopItemWidth();
  bool com = session.show_com();
  if (ImGui::Checkbox("centre of mass", &com)) session.set_show_com(com);
  if (stats.measured)
    ImGui::Text("%.1f ms (IK %.2f, draw %.1f)\n%.0f fps", stats.frame_ms, stats.ik_ms,
                stats.draw_ms, stats.fps);
  else
    ImGui::TextDisabled("frame time: not measured");
}

// The number keys' characters, and the notes of the list and the model.
void characters_section(const PosingSession& session) {
  const Model& model = session.model();
  const ModelList& list = session.model_list();
  const float column_width = content_width() / kListColumns;
  int column = 0;
  for (const ModelListEntry& e : list.entries) {
    const bool current =
        std::filesystem::path(e.path).filename() == std::filesystem::path(model.source).filename();
    const std::string label =
        std::to_string(e.key) + " " + std::filesystem::path(e.file).stem().string();
    if (column > 0) ImGui::SameLine(ImGui::GetStyle().WindowPadding.x + column_width * column);
    column = (column + 1) % kListColumns;
    if (current)
      ImGui::TextColored(kTitleColor, "%s", label.c_str());
    else
      ImGui::TextUnformatted(label.c_str());
  }
  ImGui::PushTextWrapPos(0.0f);
  for (const std::string& note : list.notes) ImGui::TextColored(kNoteColor, "%s", note.c_str());
  for (const std::string& note : model.notes) ImGui::TextColored(kNoteColor, "%s", note.c_str());
  ImGui::PopTextWrapPos();
}

// The keys and the mouse, as README.md's tables have them.
void help_section() {
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextUnformatted(kKeyHelp);
  for (const char* line : kMouseHelp) ImGui::TextDisabled("%s", line);
  ImGui::PopTextWrapPos();
}

}  // namespace

const char* const kKeyHelp =
    "1-9 character  Space FK/IK  R reset  C clear pins  L plant the feet  T pin held/pulled "
    "(blue/red)  Delete remove the selected pin  "
    "M / Shift+M mirror  K key  P play  Ctrl+S/O save/load  Ctrl+E glTF  Ctrl+Z undo  "
    "Ctrl+Shift+Z redo  V record  B balance  G walk  arrows steer  S skin  F frame  Tab hide UI  H "
    "help  Esc quit";

const char* const kMouseHelp[kMouseHelpLines] = {
    "right-drag, or drag on empty space: orbit (hold Ctrl to go below the floor)",
    "middle- or Shift-drag: pan; wheel: zoom",
    "a joint's ring (or Ctrl+click a link): select it; drag: pose it; the selected joint's arc: "
    "turn it as a dial",
    "IK: click the body: pin it; drag: move the pin's target",
    "a pin: drag to move it; click to select; right-click to remove",
    "timeline: click a key to select and pose it, drag it to move; click elsewhere to scrub",
};

PixelRect panel_in_viewport(const PanelRect& panel) {
  if (panel.empty()) return {};
  const ImVec2 scale = ImGui::GetIO().DisplayFramebufferScale;
  return {panel.x * scale.x, panel.y * scale.y, panel.width * scale.x, panel.height * scale.y};
}

PanelRect build_panel(PosingSession& session, const PanelStats& stats) {
  if (!session.ui_visible()) return {};
  ImGui::SetNextWindowPos(ImVec2(kPanelMargin, kPanelMargin), ImGuiCond_Always);
  // a fixed width; never taller than the window: what does not fit scrolls (the wheel over it)
  ImGui::SetNextWindowSizeConstraints(
      ImVec2(kPanelWidth, 0.0f),
      ImVec2(kPanelWidth, ImGui::GetIO().DisplaySize.y - 2.0f * kPanelMargin));
  const ImGuiWindowFlags flags =
      ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
      ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoSavedSettings |
      ImGuiWindowFlags_NoFocusOnAppearing | ImGuiWindowFlags_NoNav | ImGuiWindowFlags_NoMove;
  ImGui::Begin("Marionette", nullptr, flags);

  // the essentials: the character, the mode, the pins, the selection, the last message
  title_lines(session);
  ImGui::Separator();
  mode_and_pins(session);
  pin_lines(session);
  joint_section(session);
  message_line(session);

  // the rest, collapsed until opened
  if (ImGui::CollapsingHeader("Timeline")) timeline_section(session);
  if (ImGui::CollapsingHeader("Pose, view, settings")) pose_and_view_section(session, stats);
  if (ImGui::CollapsingHeader("Solver, balance, walking")) solver_section(session);
  if (ImGui::CollapsingHeader("Characters")) characters_section(session);
  ImGui::SetNextItemOpen(session.help_visible(), ImGuiCond_Always);
  session.set_help_visible(ImGui::CollapsingHeader("Keys and mouse (H)"));
  if (session.help_visible()) help_section();

  PanelRect rect;
  if (!ImGui::GetCurrentWindowRead()->Hidden) {
    const ImVec2 pos = ImGui::GetWindowPos(), size = ImGui::GetWindowSize();
    rect = {pos.x, pos.y, size.x, size.y};
  }
  ImGui::End();
  session.set_panel(panel_in_viewport(rect));
  return rect;
}

}  // namespace marionette::render
