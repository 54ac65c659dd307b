#include "marionette/posing_session.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "marionette/clip.hpp"
#include "marionette/model_file.hpp"
#include "marionette/picking.hpp"

namespace marionette {
namespace {

// Zoom limits as multiples of the character's size, so every model stays reachable.
constexpr double kMinZoomDistance = 0.05;  // x characteristic length
constexpr double kMaxZoomDistance = 40.0;  // x characteristic length

void write_vec(JsonWriter& json, const Vec3& v) {
  const double xyz[3] = {v.x, v.y, v.z};
  json.numbers(xyz);
}

}  // namespace

const char* pose_mode_name(PoseMode mode) {
  return mode == PoseMode::kForward ? "fk" : "ik";
}

bool parse_pose_mode(std::string_view text, PoseMode& out) {
  if (text == "fk") {
    out = PoseMode::kForward;
  } else if (text == "ik") {
    out = PoseMode::kInverse;
  } else {
    return false;
  }
  return true;
}

PosingSession::PosingSession(Model model, const Viewport& viewport) : viewport_(viewport) {
  set_model(std::move(model));
}

PosingSession::~PosingSession() = default;
PosingSession::PosingSession(PosingSession&&) noexcept = default;
PosingSession& PosingSession::operator=(PosingSession&&) noexcept = default;

void PosingSession::set_model(Model model) {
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
  pose_for_mode();
  frame_model();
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
  animation_time_ = 0.0;
  pose_ = Pose(model_->skeleton);
  pose_for_mode();
  refresh_residual();
}

void PosingSession::clear_pins() {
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
  gesture_button_ = button;
  press_pixel_ = last_pixel_ = pixel;
  if (button == MouseButton::kMiddle || shift) {
    gesture_ = Gesture::kPan;
    return;
  }
  if (mode_ == PoseMode::kInverse) {
    const int pin = pin_at(pixel);
    if (pin >= 0) {
      gesture_ = Gesture::kPendingPinClick;
      gesture_pin_ = pin;
      return;
    }
    if (button == MouseButton::kLeft) {
      const PickHit hit = pick_pixel(model_->skeleton, pose_, camera_, viewport_, pixel);
      if (hit.hit()) {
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
  if (gesture_ == Gesture::kNone || button != gesture_button_) return;
  if (pixel != last_pixel_) mouse_move(pixel);
  if (gesture_ == Gesture::kPendingPinClick) remove_pin(gesture_pin_);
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
  hovered_link_ =
      hovered_pin_ >= 0 ? -1 : pick_pixel(model_->skeleton, pose_, camera_, viewport_, pixel).link;
}

void PosingSession::update(double dt_seconds) {
  const double dt = std::clamp(dt_seconds, 0.0, kMaxTimeStep);
  if (mode_ == PoseMode::kForward) {
    animation_time_ += dt;
    pose_for_mode();
    return;
  }
  if (pins().empty()) return;
  for (int i = 0; i < ik_steps_; ++i) residual_ = solver_->step(pose_);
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
  residual_ = pins().empty() ? 0.0 : solver_->residual(pose_);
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
}

}  // namespace marionette
