// The posing session's façade: it owns the parts (posing_session.hpp lists them) and joins them,
// so that what one part does means the same for the others as before the parts were apart.
#include "marionette/session/posing_session.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "marionette/formats/model_file.hpp"
#include "marionette/session/framing.hpp"
#include "marionette/session/grounding.hpp"
#include "marionette/session/pins.hpp"
#include "marionette/view/joint_gizmo.hpp"

namespace marionette {

// The session as the mouse gestures see it, lent to them for one call.
class PosingSession::GestureBridge final : public GestureTarget {
 public:
  explicit GestureBridge(PosingSession& session) : s_(session) {}
  OrbitCamera& camera() override { return s_.camera_; }
  const Viewport& viewport() const override { return s_.viewport_; }
  double character_size() const override { return s_.skeleton().characteristic_length(); }
  bool pins_shown() const override { return s_.mode() == PoseMode::kInverse; }
  bool pins_editable() const override { return pins_shown() && !s_.walking() && !s_.playing(); }
  int pin_at(const Vec2& pixel) const override { return s_.pin_at(pixel); }
  PickHit pick_at(const Vec2& pixel) const override {
    return s_.character_.pick(s_.camera_, s_.viewport_, pixel);
  }
  int pin_count() const override { return static_cast<int>(s_.pins().size()); }
  Vec3 pin_target(int pin) const override {
    return s_.pins()[static_cast<std::size_t>(pin)].target;
  }
  void add_pin(const Pin& pin) override {
    Pin held = pin;  // a pin made by a click is held (pulled while its drag lasts)
    held.held = true;
    s_.add_pin(held);
  }
  void move_pin_target(int pin, const Vec3& target) override { s_.set_pin_target(pin, target); }
  void remove_pin(int pin) override { s_.remove_pin(pin); }
  void select_pin(int pin) override { s_.select_pin(pin); }
  bool joints_posable() const override { return !s_.walking() && !s_.playing(); }
  int joint_at(const Vec2& pixel) const override { return s_.joint_at(pixel); }
  int selected_arc_at(const Vec2& pixel) const override {
    if (s_.selected_joint_ < 0) return -1;
    return arc_near_pixel(
        joint_limit_marks(s_.skeleton(), s_.pose(), s_.camera_, s_.viewport_, s_.selected_joint_),
        s_.camera_, s_.viewport_, pixel);
  }
  const Skeleton& skeleton() const override { return s_.skeleton(); }
  const Pose& pose() const override { return s_.pose(); }
  int selected_joint() const override { return s_.selected_joint_; }
  void select_joint(int joint) override { s_.select_joint(joint); }
  void begin_joint_pose() override {
    // the animation stops where it is: the pose is the user's now
    if (s_.mode() == PoseMode::kForward) s_.character_.set_mode(PoseMode::kInverse);
  }
  void set_joint_values(const std::vector<double>& q) override {
    s_.character_.pose().q = q;
    forward_kinematics(s_.skeleton(), s_.character_.pose());
  }
  void end_joint_pose() override { s_.posed_by_hand(); }
  Vec3 pin_point(int pin) const override { return s_.reached(pin); }
  void drag_started(int pin) override {
    s_.pin_kinds_.drag_started(s_.character_.constraints().pins, pin);
  }
  void drag_ended(int pin) override {
    // a click (or a drag released on its point) is held at once
    s_.pin_kinds_.drag_ended(s_.character_.constraints().pins, pin);
    s_.pin_kinds_.update(s_.character_.constraints().pins, s_.pose());
  }
  bool motion_plane(Vec3& normal) const override { return planar_normal(s_.skeleton(), normal); }
  void begin_edit() override { s_.begin_edit(); }
  void checkpoint() override { s_.checkpoint(); }
  void end_edit() override { s_.end_edit(); }

 private:
  PosingSession& s_;
};

PosingSession::PosingSession(Model model, const Viewport& viewport) : viewport_(viewport) {
  set_model(std::move(model));
}

PosingSession::~PosingSession() = default;
PosingSession::PosingSession(PosingSession&&) noexcept = default;
PosingSession& PosingSession::operator=(PosingSession&&) noexcept = default;

// --- the character

void PosingSession::set_model(Model model) {
  // the old character's clip goes to its recovery file; the walker refers to the old skeleton
  if (character_.has_model()) flush_autosave();
  walk_.drop();
  character_.set_model(std::move(model));
  standing_ = is_standing(skeleton());
  gestures_.reset();
  pin_kinds_.cleared();
  status_.clear();
  // the new character's clip, files, balance and recording
  animator_.reset(skeleton());
  clip_files_.reset(model_stem(this->model()));
  balance_.turn_off();
  if (recording()) recording_.stop(status_);
  // keep the chosen solver if it applies to this character (status() says why when it does not)
  Result<void> chosen = character_.reapply_solver();
  if (!chosen) status_.fail(chosen.error());
  if (clip_files_.autosaving()) check_recovery();
  character_.pose_for_mode();
  frame_model();
  plant_feet_if_standing();
  // the new character's skin, if the skin is shown
  if (skin_visible()) (void)set_skin_visible(true);
  // nothing selected; its left/right pairs
  selected_joint_ = selected_pin_ = -1;
  Result<MirrorMap> mirror = make_mirror_map(skeleton());
  mirror_ok_ = mirror.ok();
  mirror_why_ = mirror_ok_ ? "" : mirror.error();
  mirror_ = mirror_ok_ ? std::move(mirror).value() : MirrorMap{};
}

Result<void> PosingSession::load_model(const std::filesystem::path& path) {
  Result<Model> loaded = marionette::load_model(path);
  if (!loaded) {
    status_.set_status(loaded.error());
    return make_error(status());
  }
  set_model(std::move(loaded).value());
  return {};
}

Result<void> PosingSession::select_bundled(int key) {
  const ModelListEntry* entry = model_list_.find(key);
  if (!entry) {
    status_.set_status("no character on key " + std::to_string(key));
    return make_error(status());
  }
  return load_model(entry->path);
}

Result<void> PosingSession::set_skin_visible(bool visible) {
  Result<void> shown = character_.set_skin_visible(visible);
  if (!shown) status_.fail(shown.error());
  return shown;
}

void PosingSession::toggle_skin() {
  (void)set_skin_visible(!skin_visible());
}

// --- mode and keys

void PosingSession::set_mode(PoseMode mode) {
  if (mode == this->mode()) return;
  if (mode == PoseMode::kForward && walking()) {
    Result<void> stopped = toggle_walking();
    (void)stopped;  // stopping cannot fail
  }
  cancel_gesture();
  gestures_.clear_hover();
  character_.set_mode(mode);
  plant_feet_if_standing();
  character_.refresh_residual();
}

void PosingSession::toggle_mode() {
  set_mode(mode() == PoseMode::kForward ? PoseMode::kInverse : PoseMode::kForward);
}

void PosingSession::reset_pose() {
  if (walking()) return;
  if (mode() == PoseMode::kInverse) checkpoint();
  character_.reset_pose();
}

void PosingSession::toggle_ui() {
  ui_visible_ = !ui_visible_;
  refresh_free_area();
}

void PosingSession::clear_pins() {
  if (walking()) return;  // the walker's pins
  if (!pins().empty()) checkpoint();
  character_.constraints().pins.clear();
  selected_pin_ = -1;
  gestures_.pins_cleared();
  pin_kinds_.cleared();
  character_.clear_residual();
}

// --- pins

void PosingSession::start_without_pins() {
  if (walking()) return;
  character_.constraints().pins.clear();
  selected_pin_ = -1;
  gestures_.pins_cleared();
  pin_kinds_.cleared();
  character_.clear_residual();
}

bool PosingSession::add_pin(const Pin& pin) {
  Constraints one;
  one.pins.push_back(pin);
  if (const std::string why = constraint_problem(skeleton(), one); !why.empty()) {
    status_.fail("pin refused: " + why.substr(why.find(':') + 2));
    return false;
  }
  character_.constraints().pins.push_back(pin);
  character_.refresh_residual();
  return true;
}

bool PosingSession::remove_pin(int index) {
  if (!erase_pin(character_.constraints().pins, index)) return false;
  gestures_.pin_removed(index);
  if (selected_pin_ == index)
    selected_pin_ = -1;
  else if (selected_pin_ > index)
    --selected_pin_;
  pin_kinds_.pin_removed(index);
  character_.refresh_residual();
  return true;
}

bool PosingSession::set_pin_target(int index, const Vec3& target) {
  if (!is_finite(target)) return false;
  if (!move_pin_target(character_.constraints().pins, index, target)) return false;
  character_.refresh_residual();
  return true;
}

// --- held and pulled pins, the feet

bool PosingSession::toggle_pin_kind(int index) {
  if (index < 0 || index >= static_cast<int>(pins().size()) || walking()) return false;
  checkpoint();
  pin_kinds_.toggle(character_.constraints().pins, index);
  const bool held = pins()[static_cast<std::size_t>(index)].held;
  status_.note(std::string("pin ") + std::to_string(index + 1) +
               (held ? ": held (stays put)" : ": pulled (gives way to the held pins)"));
  return true;
}

int PosingSession::pin_for_toggle() const {
  if (hovered_pin() >= 0) return hovered_pin();
  if (dragged_pin() >= 0) return dragged_pin();
  return static_cast<int>(pins().size()) - 1;
}

bool PosingSession::plant_feet() {
  if (walking()) return false;
  if (!standing_) {
    status_.fail(skeleton().name() + " does not stand (it needs a free root and legs)");
    return false;
  }
  cancel_gesture();
  checkpoint();
  if (mode() == PoseMode::kForward) {
    character_.set_mode(PoseMode::kInverse);
    gestures_.clear_hover();
  }
  // one set of feet pins: the feet's old ones go
  std::vector<Pin>& all = character_.constraints().pins;
  std::erase_if(all, [&](const Pin& pin) { return on_a_foot(skeleton(), pin); });
  pin_kinds_.cleared();
  gestures_.pins_cleared();
  const std::vector<Pin> feet = foot_pins(skeleton(), pose());
  all.insert(all.end(), feet.begin(), feet.end());
  character_.refresh_residual();
  status_.note("feet planted: " + std::to_string(feet.size()) + " held pins (C clears them)");
  return true;
}

PinMiss PosingSession::pin_miss(int index) const {
  if (mode() != PoseMode::kInverse) return PinMiss::kNone;
  return diagnose_pin(skeleton(), pose(), character_.constraints(), joint_weights(), index,
                      kPinShownError);
}

void PosingSession::plant_feet_if_standing() {
  if (mode() != PoseMode::kInverse || !standing_ || !pins().empty() || walking()) return;
  std::vector<Pin>& all = character_.constraints().pins;
  const std::vector<Pin> feet = foot_pins(skeleton(), pose());
  all.insert(all.end(), feet.begin(), feet.end());
  character_.refresh_residual();
}

void PosingSession::cancel_gesture() {
  if (gestures_.dragged_pin() >= 0)
    pin_kinds_.drag_ended(character_.constraints().pins, gestures_.dragged_pin());
  gestures_.cancel();
}

Vec3 PosingSession::reached(int pin) const {
  return pin_reached(pose(), pins()[static_cast<std::size_t>(pin)]);
}

int PosingSession::pin_at(const Vec2& pixel) const {
  if (mode() != PoseMode::kInverse) return -1;
  return pin_near_pixel(pins(), pose(), camera_, viewport_, pixel, kPinGrabRadius);
}

int PosingSession::joint_at(const Vec2& pixel) const {
  return joint_near_pixel(skeleton(), pose(), camera_, viewport_, pixel, kJointGrabRadius);
}

// --- the selection

void PosingSession::select_joint(int joint) {
  selected_joint_ = joint >= 0 && joint < skeleton().joint_count() ? joint : -1;
  if (selected_joint_ >= 0) selected_pin_ = -1;
}

void PosingSession::select_pin(int pin) {
  selected_pin_ = pin >= 0 && pin < static_cast<int>(pins().size()) ? pin : -1;
  if (selected_pin_ >= 0) selected_joint_ = -1;
}

bool PosingSession::remove_selected_pin() {
  if (selected_pin_ < 0 || walking() || gestures_.editing()) return false;
  checkpoint();
  return remove_pin(selected_pin_);
}

// --- posing by hand

void PosingSession::set_dof(int k, double value) {
  if (k < 0 || k >= skeleton().dof_count() || !std::isfinite(value) || walking()) return;
  if (playing()) animator_.pause();
  std::vector<double> q = pose().q;
  q[static_cast<std::size_t>(k)] = value;
  clamp_to_limits(skeleton(), q);
  if (q == pose().q) return;
  checkpoint();
  if (mode() == PoseMode::kForward) character_.set_mode(PoseMode::kInverse);
  character_.pose().q = std::move(q);
  forward_kinematics(skeleton(), character_.pose());
  posed_by_hand();
}

void PosingSession::posed_by_hand() {
  hold_pose_with_pins();
}

Result<void> PosingSession::mirror(MirrorDirection direction) {
  if (!mirror_ok_) {
    status_.fail("cannot mirror: " + mirror_why_);
    return make_error(status());
  }
  if (walking() || gestures_.editing()) {
    status_.fail("cannot mirror while walking or dragging");
    return make_error(status());
  }
  if (playing()) animator_.pause();
  checkpoint();
  if (mode() == PoseMode::kForward) character_.set_mode(PoseMode::kInverse);
  mirror_pose(skeleton(), mirror_, direction, character_.pose().q);
  forward_kinematics(skeleton(), character_.pose());
  posed_by_hand();
  status_.note(direction == MirrorDirection::kLeftToRight
                   ? "mirrored the left side onto the right"
                   : "mirrored the right side onto the left");
  return {};
}

// --- the view and the mouse

void PosingSession::set_viewport(const Viewport& viewport) {
  const Viewport v{std::max(viewport.width, 1), std::max(viewport.height, 1)};
  if (v.width == viewport_.width && v.height == viewport_.height) return;
  viewport_ = v;
  refresh_free_area();
}

void PosingSession::frame_model() {
  if (free_area_.empty())
    free_area_ = marionette::free_area(viewport_, ui_visible_ ? panel_ : PixelRect{});
  camera_ = framed_camera_ = default_camera(model(), viewport_, free_area_);
}

void PosingSession::set_panel(const PixelRect& panel) {
  if (panel == panel_) return;
  panel_ = panel;
  refresh_free_area();
}

void PosingSession::refresh_free_area() {
  const PixelRect area = marionette::free_area(viewport_, ui_visible_ ? panel_ : PixelRect{});
  if (area == free_area_) return;
  const bool framed = camera_framed();
  free_area_ = area;
  if (framed) {
    frame_model();
  } else {
    // the user's view, moved into the free part
    camera_.shift = shift_to_pixel(viewport_, area.center());
  }
}

bool PosingSession::camera_framed() const {
  const OrbitCamera& a = camera_;
  const OrbitCamera& b = framed_camera_;
  return a.yaw == b.yaw && a.pitch == b.pitch && a.distance == b.distance && a.target == b.target &&
         a.fov_y == b.fov_y && a.shift == b.shift;
}

PixelRect PosingSession::screen_box() const {
  return projected_bounds(camera_, viewport_, posed_bounds(skeleton(), pose()));
}

void PosingSession::mouse_down(MouseButton button, const Vec2& pixel, const Modifiers& modifiers) {
  GestureBridge bridge(*this);
  gestures_.mouse_down(bridge, button, pixel, modifiers);
}

void PosingSession::mouse_move(const Vec2& pixel) {
  GestureBridge bridge(*this);
  gestures_.mouse_move(bridge, pixel);
}

void PosingSession::mouse_up(MouseButton button, const Vec2& pixel) {
  GestureBridge bridge(*this);
  gestures_.mouse_up(bridge, button, pixel);
}

void PosingSession::scroll(double wheel_steps) {
  GestureBridge bridge(*this);
  gestures_.scroll(bridge, wheel_steps);
}

// --- time

void PosingSession::update(double dt_seconds) {
  // autosave runs on the wall clock, not the clamped one, as does the message's fading
  if (clip_files_.autosave_due(dt_seconds)) flush_autosave();
  status_.advance(dt_seconds);
  const double dt = std::isfinite(dt_seconds) ? std::clamp(dt_seconds, 0.0, kMaxTimeStep) : 0.0;

  // playback drives the pose in either mode, looping over the keys
  if (animator_.advance(dt)) {
    pose_from_clip();
    if (mode() == PoseMode::kInverse) hold_pose_with_pins();
    return;
  }
  // walking: the controller sets its pins and steps the solver; the camera follows the body
  if (walking()) {
    camera_.target += walk_.update(dt, character_);
    return;
  }
  // a joint posed by hand: the pose is the user's until the release
  if (posed_joint() >= 0) return;
  // the animation, or IK steps toward the pins (keeping the COM over the support polygon)
  character_.update(dt, balance_.support_settings(skeleton()));
  // a released pin that has settled on its target is held again
  if (mode() == PoseMode::kInverse) pin_kinds_.update(character_.constraints().pins, pose());
}

// --- keyframes, playback, undo

void PosingSession::set_playhead(double seconds) {
  if (!animator_.set_playhead(seconds) || walking()) return;
  if (mode() == PoseMode::kForward) set_mode(PoseMode::kInverse);
  pose_from_clip();
  hold_pose_with_pins();
}

void PosingSession::select_key(int index) {
  if (animator_.select_key(index)) set_playhead(clip().keys[static_cast<std::size_t>(index)].time);
}

void PosingSession::toggle_playback() {
  if (playing()) {
    animator_.pause();
    if (mode() == PoseMode::kInverse) hold_pose_with_pins();
    return;
  }
  if (!animator_.play(walking(), status_)) return;
  cancel_gesture();
  pose_from_clip();
}

void PosingSession::pose_from_clip() {
  animator_.pose_at_playhead(skeleton(), character_.pose());
}

void PosingSession::hold_pose_with_pins() {
  hold_pins_at_pose(character_.constraints().pins, pose());
  balance_.hold_com(character_);
  character_.refresh_residual();
}

bool PosingSession::undo() {
  if (gestures_.editing() || walking() || !animator_.undo(animated(), status_)) return false;
  restored();
  return true;
}

bool PosingSession::redo() {
  if (gestures_.editing() || walking() || !animator_.redo(animated(), status_)) return false;
  restored();
  return true;
}

void PosingSession::restored() {
  // restored pins are shown and pull only in inverse mode (they keep their kinds)
  pin_kinds_.cleared();
  if (mode() == PoseMode::kForward && !pins().empty()) set_mode(PoseMode::kInverse);
  gestures_.forget_hovered_pin();
  if (selected_pin_ >= static_cast<int>(pins().size())) selected_pin_ = -1;
  character_.refresh_residual();
}

// --- balance, walking, solver, recording

void PosingSession::set_balance(BalanceMode mode) {
  if (walking()) {
    status_.fail("the walker keeps its own balance: stop walking (G) first");
    return;
  }
  balance_.set(mode, character_, status_);
}

Result<void> PosingSession::toggle_walking() {
  if (walking()) {
    const double covered = walk_.stop(character_);
    balance_.turn_off();
    character_.refresh_residual();
    status_.note("walking stopped after " + format_metres(covered));
    return {};
  }
  animator_.pause();
  cancel_gesture();
  Result<Constraints> user = walk_.start(character_);
  if (!user) {
    status_.fail("walking is not available for " + skeleton().name() + ": " + user.error());
    return make_error(status());
  }
  // the user's pins and pose come back with Ctrl+Z
  animator_.checkpoint({skeleton(), character_.pose(), user->pins});
  balance_.turn_off();
  if (mode() == PoseMode::kForward) character_.set_mode(PoseMode::kInverse);
  character_.pose() = walk_.walk_pose();
  character_.refresh_residual();
  status_.note("walking: arrows steer and change speed, G stops");
  return {};
}

Result<void> PosingSession::set_solver(std::string_view name) {
  Result<void> chosen = character_.set_solver(name);
  if (!chosen) status_.fail(chosen.error());
  return chosen;
}

void PosingSession::toggle_recording() {
  if (recording())
    recording_.stop(status_);
  else
    recording_.start(model_stem(model()), status_);
}

}  // namespace marionette
