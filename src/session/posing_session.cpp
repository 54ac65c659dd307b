#include "marionette/session/posing_session.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <system_error>

#include "marionette/formats/clip_file.hpp"
#include "marionette/formats/model_file.hpp"
#include "marionette/kinematics/solvers.hpp"
#include "marionette/motion/clip.hpp"
#include "marionette/motion/skin.hpp"
#include "marionette/motion/walk.hpp"
#include "marionette/session/framing.hpp"
#include "marionette/view/picking.hpp"
#include "marionette/view/skin_picking.hpp"

namespace marionette {
namespace {

// Zoom limits as multiples of the character's size, so every model stays reachable.
constexpr double kMinZoomDistance = 0.05;  // x characteristic length
constexpr double kMaxZoomDistance = 40.0;  // x characteristic length

// Two keys closer than this are at the same time, seconds.
constexpr double kSameKeyTime = 1e-6;
// Pins whose targets are this close to the floor, as a share of the character's size, are feet on
// the floor for the support polygon.
constexpr double kFloorShare = 0.1;
// Recording folders tried per start ("<model>-rec-001" ... "-999").
constexpr int kMaxRecordingFolders = 999;

void write_vec(JsonWriter& json, const Vec3& v) {
  const double xyz[3] = {v.x, v.y, v.z};
  json.numbers(xyz);
}

// The file stem of the model's source, or its skeleton's name for a built-in one.
std::string model_stem(const Model& model) {
  std::string stem = std::filesystem::path(model.source).stem().string();
  if (stem.empty()) stem = model.skeleton.name();
  for (char& c : stem)
    if (c == '/' || c == '\\' || c == ' ') c = '_';
  return stem.empty() ? "model" : stem;
}

std::string format_seconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2f s", seconds);
  return text;
}

std::string format_metres(double metres) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3f m", metres);
  return text;
}

int key_index_at(const Clip& clip, double time) {
  for (int i = 0; i < static_cast<int>(clip.keys.size()); ++i)
    if (std::abs(clip.keys[i].time - time) < kSameKeyTime) return i;
  return -1;
}

}  // namespace

// The walking controller and the pose it drives, on the heap so that both stay put when the
// session moves (the controller keeps references to them).
struct PosingSession::WalkRun {
  Pose pose;
  std::optional<WalkController> controller;
};

PosingSession::PosingSession(Model model, const Viewport& viewport) : viewport_(viewport) {
  set_model(std::move(model));
}

PosingSession::~PosingSession() = default;
PosingSession::PosingSession(PosingSession&&) noexcept = default;
PosingSession& PosingSession::operator=(PosingSession&&) noexcept = default;

void PosingSession::set_model(Model model) {
  // the old character's clip goes to its recovery file; the walker refers to the old skeleton
  if (model_) flush_autosave();
  walk_.reset();
  other_solver_.reset();
  // the old solver refers to the old skeleton: replace it first
  solver_.reset();
  model_ = std::make_unique<Model>(std::move(model));
  solver_ = std::make_unique<DlsSolver>(model_->skeleton);
  solver_->settings().damping = std::clamp(model_->damping, kMinDamping, kMaxDamping);
  pose_ = Pose(model_->skeleton);
  animation_time_ = 0.0;
  gesture_ = Gesture::kNone;
  hovered_link_ = hovered_pin_ = -1;
  residual_ = 0.0;
  status_.clear();
  info_.clear();
  reset_animator();
  pose_for_mode();
  frame_model();
  // the new character's skin, if the skin is shown
  skin_.reset();
  if (skin_visible_) {
    skin_visible_ = false;
    (void)set_skin_visible(true);
  }
}

Result<void> PosingSession::set_skin_visible(bool visible) {
  if (visible && !skin_) {
    Result<SkinMesh> made = make_skin(model_->skeleton);
    if (!made) {
      fail(made.error());
      skin_visible_ = false;
      return make_error(made.error());
    }
    skin_ = std::make_unique<SkinMesh>(std::move(made).value());
  }
  skin_visible_ = visible;
  return {};
}

void PosingSession::toggle_skin() {
  (void)set_skin_visible(!skin_visible_);
}

PickHit PosingSession::pick_at(const Vec2& pixel) const {
  if (!skin_visible_ || !skin_)
    return pick_pixel(model_->skeleton, pose_, camera_, viewport_, pixel);
  std::vector<Rigid> bones;
  std::vector<Vec3> positions;
  skin_bone_transforms(model_->skeleton, pose_, bones);
  skin_vertices(*skin_, bones, positions);
  return pick_skin(*skin_, model_->skeleton, positions, pose_,
                   pixel_ray(camera_, viewport_, pixel));
}

void PosingSession::reset_animator() {
  clip_ = make_clip(model_->skeleton, model_->skeleton.name());
  playhead_ = 0.0;
  selected_key_ = -1;
  playing_ = false;
  undo_.clear();
  redo_.clear();
  edit_depth_ = 0;
  pending_edit_.reset();
  drag_edit_open_ = false;
  clip_path_ = model_stem(*model_) + ".clip";
  clip_revision_ = saved_revision_ = autosaved_revision_ = 0;
  autosave_elapsed_ = 0.0;
  recovery_offered_ = false;
  balance_ = BalanceMode::kOff;
  if (recording_) toggle_recording();
  // keep the chosen solver if it applies to this character
  if (solver_name_ != "dls") {
    const std::string wanted = solver_name_;
    solver_name_ = "dls";
    Result<void> chosen = set_solver(wanted);
    (void)chosen;  // status() says why when it does not apply
  }
  if (!autosave_dir_.empty()) check_recovery();
}

Result<void> PosingSession::load_model(const std::filesystem::path& path) {
  Result<Model> loaded = marionette::load_model(path);
  if (!loaded) {
    status_ = loaded.error();
    return make_error(status_);
  }
  set_model(std::move(loaded).value());
  return {};
}

Result<void> PosingSession::select_bundled(int key) {
  const ModelListEntry* entry = model_list_.find(key);
  if (!entry) {
    status_ = "no character on key " + std::to_string(key);
    return make_error(status_);
  }
  return load_model(entry->path);
}

void PosingSession::set_mode(PoseMode mode) {
  if (mode == mode_) return;
  if (mode == PoseMode::kForward && walking()) {
    Result<void> stopped = toggle_walking();
    (void)stopped;  // stopping cannot fail
  }
  mode_ = mode;
  gesture_ = Gesture::kNone;
  hovered_link_ = hovered_pin_ = -1;
  // inverse mode keeps the pose the animation reached; forward mode resumes the animation
  if (mode_ == PoseMode::kForward) pose_for_mode();
  refresh_residual();
}

void PosingSession::toggle_mode() {
  set_mode(mode_ == PoseMode::kForward ? PoseMode::kInverse : PoseMode::kForward);
}

void PosingSession::reset_pose() {
  if (walking()) return;
  if (mode_ == PoseMode::kInverse) checkpoint();
  animation_time_ = 0.0;
  pose_ = Pose(model_->skeleton);
  pose_for_mode();
  refresh_residual();
}

void PosingSession::clear_pins() {
  if (walking()) return;  // the walker's pins
  if (!pins().empty()) checkpoint();
  solver_->constraints().pins.clear();
  if (gesture_ == Gesture::kDragPin || gesture_ == Gesture::kPendingPinClick)
    gesture_ = Gesture::kNone;
  hovered_pin_ = -1;
  residual_ = 0.0;
}

Result<void> PosingSession::set_q(std::vector<double> q) {
  if (q.size() != static_cast<std::size_t>(model_->skeleton.dof_count()))
    return make_error("expected " + std::to_string(model_->skeleton.dof_count()) +
                      " joint values, got " + std::to_string(q.size()));
  for (double v : q)
    if (!std::isfinite(v)) return make_error("joint values must be finite");
  clamp_to_limits(model_->skeleton, q);
  pose_.q = std::move(q);
  forward_kinematics(model_->skeleton, pose_);
  refresh_residual();
  return {};
}

void PosingSession::set_animation_time(double seconds) {
  animation_time_ = seconds;
  if (mode_ == PoseMode::kForward) pose_for_mode();
}

void PosingSession::add_pin(const Pin& pin) {
  solver_->constraints().pins.push_back(pin);
  refresh_residual();
}

bool PosingSession::remove_pin(int index) {
  auto& pins = solver_->constraints().pins;
  if (index < 0 || index >= static_cast<int>(pins.size())) return false;
  pins.erase(pins.begin() + index);
  if (gesture_pin_ == index &&
      (gesture_ == Gesture::kDragPin || gesture_ == Gesture::kPendingPinClick))
    gesture_ = Gesture::kNone;
  else if (gesture_pin_ > index)
    --gesture_pin_;
  hovered_pin_ = -1;
  refresh_residual();
  return true;
}

bool PosingSession::set_pin_target(int index, const Vec3& target) {
  auto& pins = solver_->constraints().pins;
  if (index < 0 || index >= static_cast<int>(pins.size())) return false;
  pins[static_cast<std::size_t>(index)].target = target;
  refresh_residual();
  return true;
}

const std::vector<Pin>& PosingSession::pins() const {
  return solver_->constraints().pins;
}

Vec3 PosingSession::reached(int pin) const {
  const Pin& p = pins()[static_cast<std::size_t>(pin)];
  return point_world(pose_, p.link, p.p_body);
}

void PosingSession::set_viewport(const Viewport& viewport) {
  viewport_ = {std::max(viewport.width, 1), std::max(viewport.height, 1)};
}

void PosingSession::frame_model() {
  camera_ = default_camera(*model_, viewport_);
}

int PosingSession::pin_at(const Vec2& pixel) const {
  if (mode_ != PoseMode::kInverse) return -1;
  int best = -1;
  double best_distance = kPinGrabRadius;
  for (int i = 0; i < static_cast<int>(pins().size()); ++i) {
    for (const Vec3& p : {pins()[i].target, reached(i)}) {
      const Projection proj = world_to_pixel(camera_, viewport_, p);
      if (!proj.in_front) continue;
      const double d = glm::length(proj.pixel - pixel);
      if (d <= best_distance) {
        best_distance = d;
        best = i;
      }
    }
  }
  return best;
}

void PosingSession::mouse_down(MouseButton button, const Vec2& pixel, bool shift) {
  if (gesture_ != Gesture::kNone) return;  // one gesture at a time
  if (drag_edit_open_) {                   // a drag that ended without its release
    drag_edit_open_ = false;
    end_edit();
  }
  gesture_button_ = button;
  press_pixel_ = last_pixel_ = pixel;
  if (button == MouseButton::kMiddle || shift) {
    gesture_ = Gesture::kPan;
    return;
  }
  if (mode_ == PoseMode::kInverse && !walking() && !playing_) {
    const int pin = pin_at(pixel);
    if (pin >= 0) {
      gesture_ = Gesture::kPendingPinClick;
      gesture_pin_ = pin;
      return;
    }
    if (button == MouseButton::kLeft) {
      const PickHit hit = pick_at(pixel);
      if (hit.hit()) {
        begin_edit();  // the new pin and its drag: one edit
        checkpoint();
        drag_edit_open_ = true;
        add_pin({hit.link, hit.p_body, hit.p_world});
        start_drag(static_cast<int>(pins().size()) - 1, pixel);
        return;
      }
    }
  }
  gesture_ = Gesture::kOrbit;
}

void PosingSession::start_drag(int pin, const Vec2& grab_pixel) {
  gesture_ = Gesture::kDragPin;
  gesture_pin_ = pin;
  drag_plane_point_ = pins()[pin].target;
  drag_plane_normal_ = camera_.forward();
  // keep the target where it is relative to the grab point, so it does not jump to the cursor
  Vec3 grab;
  if (intersect_plane(pixel_ray(camera_, viewport_, grab_pixel), drag_plane_point_,
                      drag_plane_normal_, grab))
    drag_offset_ = drag_plane_point_ - grab;
  else
    drag_offset_ = Vec3(0.0);
  drag_offset_ -= dot(drag_offset_, drag_plane_normal_) * drag_plane_normal_;
}

void PosingSession::mouse_move(const Vec2& pixel) {
  const Vec2 delta = pixel - last_pixel_;
  last_pixel_ = pixel;
  switch (gesture_) {
    case Gesture::kNone:
      update_hover(pixel);
      break;
    case Gesture::kPendingPinClick:
      if (glm::length(pixel - press_pixel_) > kClickSlop) {
        if (gesture_button_ == MouseButton::kLeft) {
          begin_edit();
          checkpoint();
          drag_edit_open_ = true;
          start_drag(gesture_pin_, press_pixel_);
          mouse_move(pixel);  // now as a drag, from the press point
        } else {
          gesture_ = Gesture::kOrbit;
          orbit(camera_, pixel - press_pixel_);
        }
      }
      break;
    case Gesture::kDragPin: {
      Vec3 hit;
      if (intersect_plane(pixel_ray(camera_, viewport_, pixel), drag_plane_point_,
                          drag_plane_normal_, hit)) {
        solver_->constraints().pins[gesture_pin_].target = hit + drag_offset_;
        refresh_residual();
      }
      break;
    }
    case Gesture::kOrbit:
      orbit(camera_, delta);
      break;
    case Gesture::kPan:
      pan(camera_, viewport_, delta);
      break;
  }
}

void PosingSession::mouse_up(MouseButton button, const Vec2& pixel) {
  if (gesture_ == Gesture::kNone || button != gesture_button_) {
    if (gesture_ == Gesture::kNone && drag_edit_open_) {  // the drag was cut short
      drag_edit_open_ = false;
      end_edit();
    }
    return;
  }
  if (pixel != last_pixel_) mouse_move(pixel);
  if (gesture_ == Gesture::kPendingPinClick) {
    checkpoint();
    remove_pin(gesture_pin_);
  }
  if (drag_edit_open_) {
    drag_edit_open_ = false;
    end_edit();
  }
  gesture_ = Gesture::kNone;
  update_hover(pixel);
}

void PosingSession::mouse_leave() {
  hovered_link_ = hovered_pin_ = -1;
}

void PosingSession::scroll(double wheel_steps) {
  const double size = model_->skeleton.characteristic_length();
  zoom(camera_, wheel_steps, kMinZoomDistance * size, kMaxZoomDistance * size);
}

void PosingSession::update_hover(const Vec2& pixel) {
  if (mode_ != PoseMode::kInverse) {
    hovered_link_ = hovered_pin_ = -1;
    return;
  }
  hovered_pin_ = pin_at(pixel);
  hovered_link_ = hovered_pin_ >= 0 ? -1 : pick_at(pixel).link;
}

void PosingSession::update(double dt_seconds) {
  // autosave runs on the wall clock, not the clamped one
  if (!autosave_dir_.empty() && std::isfinite(dt_seconds) && dt_seconds > 0.0) {
    autosave_elapsed_ += dt_seconds;
    if (autosave_elapsed_ >= autosave_interval_) {
      autosave_elapsed_ = 0.0;
      flush_autosave();
    }
  }
  const double dt = std::isfinite(dt_seconds) ? std::clamp(dt_seconds, 0.0, kMaxTimeStep) : 0.0;

  // playback drives the pose in either mode, looping over the keys
  if (playing_) {
    if (clip_.keys.empty()) {
      playing_ = false;
    } else {
      playhead_ += dt;
      const double length = clip_.duration();
      if (playhead_ > clip_.end_time())
        playhead_ = length > 0.0
                        ? clip_.start_time() + std::fmod(playhead_ - clip_.start_time(), length)
                        : clip_.start_time();
      pose_from_clip();
      if (mode_ == PoseMode::kInverse) hold_pose_with_pins();
      return;
    }
  }

  // walking: the controller sets its pins and steps the solver; the camera follows the body
  if (walk_) {
    const Vec3 before = walk_->pose.world_from_body[0].translation;
    walk_->controller->update(dt);
    pose_ = walk_->pose;
    const Vec3 moved = pose_.world_from_body[0].translation - before;
    camera_.target += Vec3(moved.x, moved.y, 0.0);
    refresh_residual();
    return;
  }

  if (mode_ == PoseMode::kForward) {
    animation_time_ += dt;
    pose_for_mode();
    return;
  }
  if (solver_->constraints().rows() == 0) return;
  for (int i = 0; i < ik_steps_; ++i) step_solver();
}

void PosingSession::step_solver() {
  Constraints& c = solver_->constraints();
  if (balance_ == BalanceMode::kSupport) {
    SupportBalance settings;
    settings.floor_height = support_floor_height();
    update_support_balance(model_->skeleton, pose_, c, settings);
  }
  if (!other_solver_) {
    residual_ = solver_->step(pose_);
    return;
  }
  // the other solver works on the same pins, weights and damping
  other_solver_->constraints() = c;
  other_solver_->set_weights(solver_->weights());
  other_solver_->settings().damping = damping();
  residual_ = other_solver_->step(pose_);
}

double PosingSession::damping() const {
  return solver_->settings().damping;
}

void PosingSession::set_damping(double delta) {
  if (!std::isfinite(delta)) return;
  solver_->settings().damping = std::clamp(delta, kMinDamping, kMaxDamping);
}

void PosingSession::set_ik_steps_per_frame(int steps) {
  ik_steps_ = std::clamp(steps, kMinIkSteps, kMaxIkSteps);
}

void PosingSession::pose_for_mode() {
  if (mode_ == PoseMode::kForward) {
    sample_model_motion(*model_, animation_time_, pose_.q);
    forward_kinematics(model_->skeleton, pose_);
  }
}

void PosingSession::refresh_residual() {
  residual_ = solver_->constraints().rows() == 0 ? 0.0 : solver_->residual(pose_);
}
// --- messages

void PosingSession::note(std::string message) {
  info_ = std::move(message);
  status_.clear();
}

void PosingSession::fail(std::string message) {
  status_ = std::move(message);
  info_.clear();
}

// --- keyframes

void PosingSession::set_playhead(double seconds) {
  if (!std::isfinite(seconds)) return;
  playhead_ = std::clamp(seconds, 0.0, kMaxKeyTime);
  if (clip_.keys.empty() || walking() || playing_) return;
  if (mode_ == PoseMode::kForward) set_mode(PoseMode::kInverse);
  pose_from_clip();
  hold_pose_with_pins();
}

void PosingSession::set_key_step(double seconds) {
  if (std::isfinite(seconds)) key_step_ = std::clamp(seconds, kMinKeyStep, kMaxKeyStep);
}

void PosingSession::store_key() {
  playing_ = false;
  checkpoint();
  set_key(clip_, playhead_, pose_.q);
  selected_key_ = key_index_at(clip_, playhead_);
  clip_changed();
  note("key " + std::to_string(selected_key_ + 1) + " of " + std::to_string(clip_.keys.size()) +
       " at " + format_seconds(playhead_));
  playhead_ = std::min(playhead_ + key_step_, kMaxKeyTime);
}

void PosingSession::select_key(int index) {
  if (index < 0 || index >= static_cast<int>(clip_.keys.size())) {
    selected_key_ = -1;
    return;
  }
  selected_key_ = index;
  playing_ = false;
  set_playhead(clip_.keys[static_cast<std::size_t>(index)].time);
}

Result<void> PosingSession::move_key(int index, double seconds) {
  if (index < 0 || index >= static_cast<int>(clip_.keys.size())) {
    fail("no key " + std::to_string(index + 1));
    return make_error(status_);
  }
  if (!std::isfinite(seconds) || seconds < 0.0 || seconds > kMaxKeyTime) {
    fail("a key's time must be between 0 and " + format_seconds(kMaxKeyTime));
    return make_error(status_);
  }
  const int other = key_index_at(clip_, seconds);
  if (other >= 0 && other != index) {
    fail("key " + std::to_string(other + 1) + " is already at " + format_seconds(seconds));
    return make_error(status_);
  }
  if (clip_.keys[static_cast<std::size_t>(index)].time == seconds) return {};
  checkpoint();
  std::vector<double> q = std::move(clip_.keys[static_cast<std::size_t>(index)].q);
  clip_.keys.erase(clip_.keys.begin() + index);
  set_key(clip_, seconds, std::move(q));
  selected_key_ = key_index_at(clip_, seconds);
  clip_changed();
  return {};
}

void PosingSession::delete_key(int index) {
  if (index < 0 || index >= static_cast<int>(clip_.keys.size())) return;
  checkpoint();
  clip_.keys.erase(clip_.keys.begin() + index);
  if (clip_.keys.empty()) playing_ = false;
  selected_key_ = -1;
  clip_changed();
}

void PosingSession::repose_key(int index) {
  if (index < 0 || index >= static_cast<int>(clip_.keys.size())) return;
  checkpoint();
  clip_.keys[static_cast<std::size_t>(index)].q = pose_.q;
  selected_key_ = index;
  clip_changed();
  note("key " + std::to_string(index + 1) + " re-posed");
}

void PosingSession::toggle_playback() {
  if (playing_) {
    playing_ = false;
    if (mode_ == PoseMode::kInverse) hold_pose_with_pins();
    return;
  }
  if (clip_.keys.empty()) {
    fail("no keys to play: K stores the pose as a key");
    return;
  }
  if (walking()) {
    fail("stop walking (G) to play the clip");
    return;
  }
  if (playhead_ < clip_.start_time() || playhead_ >= clip_.end_time())
    playhead_ = clip_.start_time();
  gesture_ = Gesture::kNone;
  playing_ = true;
  pose_from_clip();
}

void PosingSession::pose_from_clip() {
  sample_clip(model_->skeleton, clip_, playhead_, pose_.q);
  forward_kinematics(model_->skeleton, pose_);
}

void PosingSession::hold_pose_with_pins() {
  for (Pin& pin : solver_->constraints().pins)
    pin.target = point_world(pose_, pin.link, pin.p_body);
  if (balance_ == BalanceMode::kFixed) {
    const Vec3 com = center_of_mass(model_->skeleton, pose_);
    solver_->constraints().com.x = com.x;
    solver_->constraints().com.y = com.y;
  }
  refresh_residual();
}

// --- undo and redo

PosingSession::Snapshot PosingSession::snapshot() const {
  return {clip_, pose_.q, pins(), selected_key_, playhead_};
}

void PosingSession::restore(const Snapshot& snap) {
  clip_ = snap.clip;
  clip_changed();
  selected_key_ = snap.selected_key;
  playhead_ = snap.playhead;
  playing_ = false;
  solver_->constraints().pins = snap.pins;
  pose_.q = snap.q;
  forward_kinematics(model_->skeleton, pose_);
  if (mode_ == PoseMode::kForward && !snap.pins.empty()) set_mode(PoseMode::kInverse);
  hovered_pin_ = -1;
  refresh_residual();
}

void PosingSession::checkpoint() {
  if (edit_depth_ > 0) {
    // inside begin_edit / end_edit: the state at begin_edit, recorded on the first change
    if (!pending_edit_) return;
    undo_.push_back(std::move(*pending_edit_));
    pending_edit_.reset();
  } else {
    undo_.push_back(snapshot());
  }
  if (static_cast<int>(undo_.size()) > kMaxUndo) undo_.erase(undo_.begin());
  redo_.clear();
}

void PosingSession::begin_edit() {
  if (edit_depth_++ == 0) pending_edit_ = std::make_unique<Snapshot>(snapshot());
}

void PosingSession::end_edit() {
  if (edit_depth_ > 0 && --edit_depth_ == 0) pending_edit_.reset();
}

bool PosingSession::undo() {
  if (undo_.empty() || gesture_ == Gesture::kDragPin || walking()) return false;
  redo_.push_back(snapshot());
  restore(undo_.back());
  undo_.pop_back();
  note("undone (" + std::to_string(undo_.size()) + " more)");
  return true;
}

bool PosingSession::redo() {
  if (redo_.empty() || gesture_ == Gesture::kDragPin || walking()) return false;
  undo_.push_back(snapshot());
  restore(redo_.back());
  redo_.pop_back();
  note("redone (" + std::to_string(redo_.size()) + " more)");
  return true;
}

// --- the clip file

Result<void> PosingSession::save_clip() {
  if (clip_path_.empty()) {
    fail("no clip file to save to");
    return make_error(status_);
  }
  Result<void> saved = save_clip_file(clip_, clip_path_);
  if (!saved) {
    fail("cannot save the clip: " + saved.error());
    return make_error(status_);
  }
  saved_revision_ = clip_revision_;
  // the work is safe in the file: the recovery file would only offer it again
  if (!autosave_dir_.empty()) {
    std::error_code ec;
    std::filesystem::remove(autosave_file(), ec);
    autosaved_revision_ = clip_revision_;
  }
  note("saved " + std::to_string(clip_.keys.size()) + " keys to " + clip_path_.string());
  return {};
}

Result<void> PosingSession::load_clip() {
  Result<Clip> loaded = load_clip_file(clip_path_, &model_->skeleton);
  if (!loaded) {
    fail(loaded.error());
    return make_error(status_);
  }
  playing_ = false;
  checkpoint();
  clip_ = std::move(loaded).value();
  selected_key_ = -1;
  clip_changed();
  saved_revision_ = clip_revision_;
  playhead_ = clip_.keys.empty() ? 0.0 : clip_.end_time() + key_step_;
  note("loaded " + std::to_string(clip_.keys.size()) + " keys from " + clip_path_.string());
  return {};
}

// --- autosave

void PosingSession::set_autosave(std::filesystem::path directory, double interval_seconds) {
  autosave_dir_ = std::move(directory);
  autosave_interval_ =
      std::isfinite(interval_seconds) && interval_seconds > 0.0 ? interval_seconds : 1.0;
  autosave_elapsed_ = 0.0;
}

std::filesystem::path PosingSession::autosave_file() const {
  if (autosave_dir_.empty()) return {};
  return autosave_dir_ / (model_stem(*model_) + ".clip");
}

Result<void> PosingSession::write_autosave() {
  std::error_code ec;
  if (clip_.keys.empty()) {
    std::filesystem::remove(autosave_file(), ec);
    return {};
  }
  std::filesystem::create_directories(autosave_dir_, ec);
  if (ec) return make_error(autosave_dir_.string() + ": " + ec.message());
  return save_clip_file(clip_, autosave_file());
}

void PosingSession::flush_autosave() {
  if (autosave_dir_.empty() || clip_revision_ == autosaved_revision_) return;
  Result<void> written = write_autosave();
  if (!written) {
    fail("autosave failed: " + written.error());
    return;
  }
  autosaved_revision_ = clip_revision_;
}

void PosingSession::check_recovery() {
  recovery_offered_ = false;
  const std::filesystem::path file = autosave_file();
  std::error_code ec;
  if (file.empty() || !std::filesystem::exists(file, ec)) return;
  Result<Clip> loaded = load_clip_file(file, &model_->skeleton);
  if (!loaded) {
    fail("autosave not restored: " + loaded.error());
    return;
  }
  if (loaded->keys.empty()) return;
  if (!clip_.keys.empty()) {
    recovery_offered_ = true;
    note("an autosave of this character's clip is there: Restore in the timeline");
    return;
  }
  Result<void> restored = restore_recovery();
  (void)restored;  // it loaded a moment ago; restore_recovery says so if not
}

Result<void> PosingSession::restore_recovery() {
  const std::filesystem::path file = autosave_file();
  Result<Clip> loaded = load_clip_file(file, &model_->skeleton);
  recovery_offered_ = false;
  if (!loaded) {
    fail("autosave not restored: " + loaded.error());
    return make_error(status_);
  }
  checkpoint();
  clip_ = std::move(loaded).value();
  selected_key_ = -1;
  playing_ = false;
  clip_changed();
  autosaved_revision_ = clip_revision_;  // what the file holds; still unsaved
  playhead_ = clip_.keys.empty() ? 0.0 : clip_.end_time() + key_step_;
  note("restored " + std::to_string(clip_.keys.size()) + " keys from the autosave " +
       file.string());
  return {};
}

void PosingSession::discard_recovery() {
  std::error_code ec;
  std::filesystem::remove(autosave_file(), ec);
  recovery_offered_ = false;
  autosaved_revision_ = -1;  // the current clip is not in the file any more
  note("autosave discarded");
}

// --- balance

double PosingSession::support_floor_height() const {
  return kFloorShare * model_->skeleton.characteristic_length();
}

std::vector<Point2> PosingSession::support() const {
  return support_polygon(solver_->constraints(), support_floor_height());
}

void PosingSession::set_balance(BalanceMode mode) {
  if (walking()) {
    fail("the walker keeps its own balance: stop walking (G) first");
    return;
  }
  balance_ = mode;
  ComConstraint& com = solver_->constraints().com;
  com = ComConstraint{};
  if (mode != BalanceMode::kOff) last_balance_ = mode;
  if (mode == BalanceMode::kFixed) {
    const Vec3 c = center_of_mass(model_->skeleton, pose_);
    com = {true, c.x, c.y, kBalanceWeight};
    note("balance: the centre of mass stays over (" + format_metres(c.x) + ", " +
         format_metres(c.y) + ")");
  } else if (mode == BalanceMode::kSupport) {
    note(support().size() >= 3
             ? "balance: the centre of mass stays inside the feet's support polygon"
             : "balance: pin at least three points on the floor to make a support polygon");
  } else {
    note("balance off");
  }
  refresh_residual();
}

void PosingSession::toggle_balance() {
  set_balance(balance_ == BalanceMode::kOff ? last_balance_ : BalanceMode::kOff);
}

// --- walking

Result<void> PosingSession::toggle_walking() {
  if (walk_) {
    const double covered = walk_->controller->distance();
    walk_.reset();
    solver_->constraints() = Constraints{};
    balance_ = BalanceMode::kOff;
    refresh_residual();
    note("walking stopped after " + format_metres(covered));
    return {};
  }
  playing_ = false;
  gesture_ = Gesture::kNone;
  auto run = std::make_unique<WalkRun>();
  run->pose = Pose(model_->skeleton);
  // the controller replaces the constraints: keep the user's until it is made
  const Constraints before = solver_->constraints();
  Result<WalkController> made = WalkController::create(model_->skeleton, *solver_, run->pose);
  if (!made) {
    solver_->constraints() = before;
    fail("walking is not available for " + model_->skeleton.name() + ": " + made.error());
    return make_error(status_);
  }
  {
    // the user's pins and pose come back with Ctrl+Z
    Constraints walker = solver_->constraints();
    solver_->constraints() = before;
    checkpoint();
    solver_->constraints() = std::move(walker);
  }
  run->controller.emplace(std::move(made).value());
  walk_ = std::move(run);
  balance_ = BalanceMode::kOff;
  if (mode_ == PoseMode::kForward) mode_ = PoseMode::kInverse;
  pose_ = walk_->pose;
  refresh_residual();
  note("walking: arrows steer and change speed, G stops");
  return {};
}

void PosingSession::steer(int steps) {
  if (!walk_) return;
  double& rate = walk_->controller->settings().turn_rate;
  rate = std::clamp(rate + kTurnStep * steps, -kMaxTurnRate, kMaxTurnRate);
}

void PosingSession::change_speed(int steps) {
  if (!walk_) return;
  const double size = model_->skeleton.characteristic_length();
  double& speed = walk_->controller->settings().speed;
  // a tenth to three times the default of 0.3 x size per second
  speed = std::clamp(speed * std::pow(kSpeedFactor, steps), 0.03 * size, 0.9 * size);
}

double PosingSession::walk_speed() const {
  return walk_ ? walk_->controller->settings().speed : 0.0;
}

double PosingSession::walk_turn_rate() const {
  return walk_ ? walk_->controller->settings().turn_rate : 0.0;
}

double PosingSession::walk_distance() const {
  return walk_ ? walk_->controller->distance() : 0.0;
}

// --- solver settings

Result<void> PosingSession::set_solver(std::string_view name) {
  if (name == "dls") {
    other_solver_.reset();
    solver_name_ = "dls";
    return {};
  }
  Result<std::unique_ptr<Solver>> made = make_solver(name, model_->skeleton);
  if (!made) {
    fail(made.error());
    return make_error(status_);
  }
  other_solver_ = std::move(made).value();
  solver_name_ = std::string(name);
  return {};
}

std::string PosingSession::solver_limitations() const {
  std::string notes;
  auto add = [&](const std::string& s) {
    if (!s.empty()) notes += (notes.empty() ? "" : "; ") + s;
  };
  if (walking()) add("walking always uses dls");
  if (other_solver_) {
    // what the method cannot do with the current constraints (solvers.hpp's table)
    other_solver_->constraints() = solver_->constraints();
    add(other_solver_->unsupported());
    if (rest_pull()) add("rest pull is dls only");
    if (solver_name_ == "fabrik") add("fabrik ignores joint weights");
  }
  return notes;
}

void PosingSession::set_joint_weight(int dof, double weight) {
  if (dof < 0 || dof >= model_->skeleton.dof_count() || !std::isfinite(weight)) return;
  std::vector<double> w = solver_->weights();
  w[static_cast<std::size_t>(dof)] = std::clamp(weight, kMinJointWeight, kMaxJointWeight);
  solver_->set_weights(std::move(w));
}

void PosingSession::set_rest_pull(bool on) {
  solver_->settings().rest_pull = on ? kRestPull : 0.0;
}

// --- recording

void PosingSession::toggle_recording() {
  if (recording_) {
    recording_ = false;
    note("recorded " + std::to_string(recorded_frames_) + " frames in " + recording_dir_.string());
    return;
  }
  std::error_code ec;
  const std::filesystem::path root = recording_root_.empty() ? "." : recording_root_;
  for (int n = 1; n <= kMaxRecordingFolders; ++n) {
    char suffix[16];
    std::snprintf(suffix, sizeof suffix, "-rec-%03d", n);
    const std::filesystem::path dir = root / (model_stem(*model_) + suffix);
    if (std::filesystem::exists(dir, ec)) continue;
    if (!std::filesystem::create_directories(dir, ec)) {
      fail("cannot record: " + dir.string() + ": " + ec.message());
      return;
    }
    recording_dir_ = dir;
    recorded_frames_ = 0;
    recording_ = true;
    note("recording PNG frames to " + dir.string() + " (V stops)");
    return;
  }
  fail("cannot record: " + root.string() + " already has " + std::to_string(kMaxRecordingFolders) +
       " recordings of this character");
}

std::filesystem::path PosingSession::next_frame_path() {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.png", ++recorded_frames_);
  return recording_dir_ / name;
}

void PosingSession::recording_failed(const std::string& error) {
  recording_ = false;
  fail("recording stopped: " + error);
}

void write_session_state(JsonWriter& json, const PosingSession& session) {
  const Model& model = session.model();
  json.key("mode").value(pose_mode_name(session.mode()));
  json.key("model").value(std::filesystem::path(model.source).stem().string());
  json.key("model_name").value(model.skeleton.name());
  json.key("model_file").value(model.source);
  json.key("q").numbers(session.pose().q);
  json.key("pins").begin_array();
  for (int i = 0; i < static_cast<int>(session.pins().size()); ++i) {
    const Pin& pin = session.pins()[i];
    json.begin_object().key("link").value(model.skeleton.link(pin.link).name);
    json.key("body_point");
    write_vec(json, pin.p_body);
    json.key("target");
    write_vec(json, pin.target);
    json.key("reached");
    write_vec(json, session.reached(i));
    json.end_object();
  }
  json.end_array();
  const OrbitCamera& c = session.camera();
  json.key("camera").begin_object();
  json.key("yaw").value(c.yaw).key("pitch").value(c.pitch).key("distance").value(c.distance);
  json.key("target");
  write_vec(json, c.target);
  json.key("fov_y").value(c.fov_y).end_object();
  json.key("viewport").begin_array();
  json.value(session.viewport().width).value(session.viewport().height).end_array();
  json.key("damping").value(session.damping());
  json.key("ik_steps_per_frame").value(session.ik_steps_per_frame());
  json.key("animation_time").value(session.animation_time());
  json.key("residual").value(session.residual());
  json.key("skin").value(session.skin_visible());
  // the animator's state
  const Clip& clip = session.clip();
  json.key("clip").begin_object();
  json.key("path").value(session.clip_path().string());
  json.key("modified").value(session.clip_modified());
  json.key("keys").begin_array();
  for (const ClipKey& key : clip.keys) {
    json.begin_object().key("time").value(key.time);
    json.key("q").numbers(key.q);
    json.end_object();
  }
  json.end_array().end_object();
  json.key("playhead").value(session.playhead());
  json.key("playing").value(session.playing());
  json.key("selected_key").value(session.selected_key());
  json.key("key_step").value(session.key_step());
  json.key("undo_depth").value(session.undo_depth());
  json.key("redo_depth").value(session.redo_depth());
  json.key("balance").value(balance_mode_name(session.balance()));
  json.key("walking").value(session.walking());
  json.key("solver").value(session.solver_name());
  json.key("rest_pull").value(session.rest_pull());
  json.key("recording").value(session.recording());
  json.key("recorded_frames").value(session.recorded_frames());
  json.key("status").value(session.status());
  json.key("info").value(session.info());
}

}  // namespace marionette
