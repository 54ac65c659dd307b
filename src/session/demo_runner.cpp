// DemoRunner: a demo script played on a PosingSession at a fixed time step (demo_runner.hpp).
//
// A timed action at fraction s = (t - start) / duration of its way (clamped to [0, 1]) sets:
//   move to / by   target = from + s (to - from)
//   move arc       target = c + R(axis, s angle) (from - c),  c = from + offset  (Rodrigues)
//   drag           cursor = p_from + s (p_to - p_from), a mouse move to it
//   camera         yaw, pitch, distance, target = from + s (to - from)
//   orbit          orbit() by delta (s - s_before), in pixels
#include "marionette/session/demo_runner.hpp"

#include <algorithm>
#include <cmath>

#include "marionette/formats/model_file.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/motion/walk.hpp"
#include "marionette/session/framing.hpp"

namespace marionette {

namespace {

// Slack when comparing an action's time with a frame's, seconds (times are sums of decimals).
constexpr double kTimeSlack = 1e-9;
// Links listed in an "unknown link" error.
constexpr std::size_t kMaxLinksListed = 8;

Vec3 rotate_about(const Vec3& v, const Vec3& unit_axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return v * c + glm::cross(unit_axis, v) * s + unit_axis * glm::dot(unit_axis, v) * (1.0 - c);
}

std::string link_list(const Skeleton& skeleton) {
  std::string out;
  const std::size_t n = static_cast<std::size_t>(skeleton.link_count());
  for (std::size_t i = 0; i < std::min(n, kMaxLinksListed); ++i)
    out += (i ? ", " : "") + skeleton.link(static_cast<int>(i)).name;
  if (n > kMaxLinksListed) out += ", ...";
  return out;
}

}  // namespace

struct DemoRunner::Running {
  const DemoAction* action = nullptr;
  Vec3 from{0.0}, to{0.0};              // moves: the target's way
  Vec2 from_pixel{0.0}, to_pixel{0.0};  // drag
  OrbitCamera camera_from, camera_to;
  double done = 0.0;  // the fraction already applied (orbit)
};

Result<DemoRunner> DemoRunner::create(const DemoScript& script, PosingSession& session,
                                      const DemoRunnerOptions& options) {
  if (options.fps < 1) return make_error(script.file + ": the frame rate must be at least 1");
  DemoRunner r;
  r.script_ = script;
  r.session_ = &session;
  r.fps_ = options.fps;
  r.frame_count_ = 1 + static_cast<int>(std::lround(script.duration * options.fps));

  // check what needs the characters, following the model changes through the script
  const Model* current = &session.model();
  for (const DemoAction& a : r.script_.actions) {
    if (a.op == DemoOp::kModel) {
      if (!r.models_.count(a.name)) {
        std::filesystem::path path = a.name;
        const bool bare = a.name.find('/') == std::string::npos && !path.has_extension();
        std::error_code ec;
        if (bare) {
          for (const char* ext : {".model", ".urdf", ".bvh"}) {
            path = options.models_dir / (a.name + ext);
            if (std::filesystem::exists(path, ec)) break;
          }
          if (!std::filesystem::exists(path, ec))
            return make_error(r.where(a) + "no bundled model named '" + a.name + "' in " +
                              options.models_dir.string() +
                              " (give a file name like 'my.model' for another character)");
        } else if (path.is_relative()) {
          path = r.script_.directory / path;
        }
        Result<Model> loaded = load_model(path);
        if (!loaded) return make_error(r.where(a) + loaded.error());
        r.models_.emplace(a.name, std::move(loaded).value());
      }
      current = &r.models_.at(a.name);
    } else if (a.op == DemoOp::kPin) {
      if (current->skeleton.find_link(a.link) < 0)
        return make_error(r.where(a) + "the character '" + current->skeleton.name() +
                          "' has no link '" + a.link +
                          "' (its links: " + link_list(current->skeleton) + ")");
    } else if (a.op == DemoOp::kWalkStart) {
      Pose pose(current->skeleton);
      DlsSolver solver(current->skeleton);
      Result<WalkController> walk = WalkController::create(current->skeleton, solver, pose);
      if (!walk)
        return make_error(r.where(a) + "'" + current->skeleton.name() +
                          "' cannot walk: " + walk.error());
    }
  }
  return r;
}

std::string DemoRunner::where(const DemoAction& a) const {
  return script_.file + ":" + std::to_string(a.line) + ": ";
}

int DemoRunner::pin_index(const std::string& name) const {
  const auto it = std::find(pin_names_.begin(), pin_names_.end(), name);
  return it == pin_names_.end() ? -1 : static_cast<int>(it - pin_names_.begin());
}

Result<void> DemoRunner::advance() {
  if (done()) return make_error(script_.file + ": the demo has ended");
  const double now = frame_ * seconds_per_frame();
  const bool last = frame_ + 1 == frame_count_;
  // the timed actions under way reach now first, so an action starting now sees where they are
  Result<void> before = progress(now, last);
  if (!before) return before;
  // the actions due by now (on the last frame: all of them), in script order
  while (next_action_ < script_.actions.size() &&
         (last || script_.actions[next_action_].start <= now + kTimeSlack)) {
    Result<void> applied = apply(script_.actions[next_action_], now);
    if (!applied) return applied;
    ++next_action_;
  }
  // and the ones that just started take their first step (progress is idempotent for a time)
  Result<void> moved = progress(now, last);
  if (!moved) return moved;
  session_->update(seconds_per_frame());
  ++frame_;
  return {};
}

Result<void> DemoRunner::apply(const DemoAction& a, double now) {
  PosingSession& s = *session_;
  auto running = std::make_shared<Running>();
  running->action = &a;
  switch (a.op) {
    case DemoOp::kModel:
      s.set_model(models_.at(a.name));
      pin_names_.clear();
      running_.clear();
      return {};
    case DemoOp::kMode:
      s.set_mode(a.mode);
      return {};
    case DemoOp::kCamera:
    case DemoOp::kCameraFrame:
      running->camera_from = s.camera();
      if (a.op == DemoOp::kCameraFrame) {
        running->camera_to = default_camera(s.model(), s.viewport(), s.free_area());
      } else {
        running->camera_to = s.camera();
        running->camera_to.yaw = a.yaw;
        running->camera_to.pitch = a.pitch;
        running->camera_to.distance = a.distance;
        if (a.has_target) running->camera_to.target = a.point;
      }
      break;
    case DemoOp::kOrbit:
      break;
    case DemoOp::kZoom:
      s.scroll(a.seconds);
      return {};
    case DemoOp::kPin: {
      // what a left press on the body does: the pin's target starts at its point
      const int link = s.skeleton().find_link(a.link);
      s.add_pin({link, a.point, point_world(s.pose(), link, a.point)});
      pin_names_.push_back(a.name);
      return {};
    }
    case DemoOp::kPinClick: {
      if (s.mode() != PoseMode::kInverse)
        return make_error(where(a) + "a click pins only in ik mode (add 'mode ik' before it)");
      if (s.dragged_pin() >= 0) return make_error(where(a) + "a click while a drag is under way");
      const std::size_t before = s.pins().size();
      s.mouse_down(MouseButton::kLeft, a.pixel, false);
      s.mouse_up(MouseButton::kLeft, a.pixel);
      if (s.pins().size() != before + 1)
        return make_error(
            where(a) + "the click at " + format_number(a.pixel.x) + " " + format_number(a.pixel.y) +
            " hit no part of the character (or a pin's marker) at " + format_number(now) + " s");
      pin_names_.push_back(a.name);
      return {};
    }
    case DemoOp::kUnpin: {
      const int i = pin_index(a.name);
      if (i >= 0) {
        s.remove_pin(i);
        pin_names_.erase(pin_names_.begin() + i);
      }
      return {};
    }
    case DemoOp::kClearPins:
      s.clear_pins();
      pin_names_.clear();
      return {};
    case DemoOp::kMoveTo:
    case DemoOp::kMoveBy:
    case DemoOp::kMoveArc: {
      const int i = pin_index(a.name);
      if (i < 0) return make_error(where(a) + "no pin named '" + a.name + "' now");
      running->from = s.pins()[static_cast<std::size_t>(i)].target;
      running->to = a.op == DemoOp::kMoveTo ? a.point : running->from + a.point;
      break;
    }
    case DemoOp::kDrag: {
      const int i = pin_index(a.name);
      if (i < 0) return make_error(where(a) + "no pin named '" + a.name + "' now");
      if (s.mode() != PoseMode::kInverse)
        return make_error(where(a) + "pins are dragged only in ik mode (add 'mode ik' before it)");
      const Projection p = world_to_pixel(s.camera(), s.viewport(), s.pins()[i].target);
      if (!p.in_front) return make_error(where(a) + "pin '" + a.name + "' is behind the camera");
      running->to_pixel = a.relative ? p.pixel + a.pixel : a.pixel;
      if (glm::length(running->to_pixel - p.pixel) <= PosingSession::kClickSlop)
        return make_error(where(a) + "the drag moves the cursor only " +
                          format_number(glm::length(running->to_pixel - p.pixel)) +
                          " pixels: that is a click, which removes the pin");
      if (s.pin_at(p.pixel) != i)
        return make_error(where(a) + "another pin's marker is nearer pin '" + a.name +
                          "' on screen, so a press there would not grab it");
      running->from_pixel = p.pixel;
      s.mouse_down(MouseButton::kLeft, p.pixel, false);
      break;
    }
    case DemoOp::kBalance:
      s.set_balance(a.balance);
      return {};
    case DemoOp::kIkSteps:
      s.set_ik_steps_per_frame(a.steps);
      return {};
    case DemoOp::kDamping:
      s.set_damping(a.seconds);
      return {};
    case DemoOp::kKey:
      s.store_key();
      return {};
    case DemoOp::kPlayhead:
      s.set_playhead(a.seconds);
      return {};
    case DemoOp::kPlay:
      if (!s.playing()) s.toggle_playback();
      if (!s.playing())
        return make_error(where(a) + "cannot play: " +
                          (s.status().empty() ? std::string("no keys") : s.status()));
      return {};
    case DemoOp::kPause:
      if (s.playing()) s.toggle_playback();
      return {};
    case DemoOp::kWalkStart: {
      if (s.walking()) return {};
      Result<void> started = s.toggle_walking();
      if (!started) return make_error(where(a) + started.error());
      pin_names_.clear();
      running_.erase(std::remove_if(running_.begin(), running_.end(),
                                    [](const auto& r) {
                                      return r->action->op != DemoOp::kCamera &&
                                             r->action->op != DemoOp::kCameraFrame &&
                                             r->action->op != DemoOp::kOrbit;
                                    }),
                     running_.end());
      return {};
    }
    case DemoOp::kWalkStop:
      if (s.walking()) {
        Result<void> stopped = s.toggle_walking();
        if (!stopped) return make_error(where(a) + stopped.error());
      }
      pin_names_.clear();
      return {};
    case DemoOp::kSteer:
      s.steer(a.steps);
      return {};
    case DemoOp::kSpeed:
      s.change_speed(a.steps);
      return {};
  }
  running_.push_back(std::move(running));
  (void)now;
  return {};
}

Result<void> DemoRunner::progress(double now, bool finish_all) {
  PosingSession& s = *session_;
  for (auto it = running_.begin(); it != running_.end();) {
    Running& r = **it;
    const DemoAction& a = *r.action;
    const double f =
        finish_all || a.duration <= 0.0 ? 1.0 : std::clamp((now - a.start) / a.duration, 0.0, 1.0);
    switch (a.op) {
      case DemoOp::kMoveTo:
      case DemoOp::kMoveBy:
      case DemoOp::kMoveArc: {
        const int i = pin_index(a.name);
        if (i < 0) break;  // unpinned meanwhile
        const Vec3 target = a.op == DemoOp::kMoveArc
                                ? r.from + a.point + rotate_about(-a.point, a.axis, f * a.angle)
                                : r.from + f * (r.to - r.from);
        s.set_pin_target(i, target);
        break;
      }
      case DemoOp::kDrag:
        s.mouse_move(r.from_pixel + f * (r.to_pixel - r.from_pixel));
        if (f >= 1.0) s.mouse_up(MouseButton::kLeft, r.to_pixel);
        break;
      case DemoOp::kCamera:
      case DemoOp::kCameraFrame: {
        OrbitCamera& c = s.camera();
        c.yaw = r.camera_from.yaw + f * (r.camera_to.yaw - r.camera_from.yaw);
        c.pitch = r.camera_from.pitch + f * (r.camera_to.pitch - r.camera_from.pitch);
        c.distance = r.camera_from.distance + f * (r.camera_to.distance - r.camera_from.distance);
        // without a target of its own the camera keeps following a walk
        if (a.op == DemoOp::kCameraFrame || a.has_target)
          c.target = r.camera_from.target + f * (r.camera_to.target - r.camera_from.target);
        break;
      }
      case DemoOp::kOrbit:
        orbit(s.camera(), (f - r.done) * a.pixel);
        r.done = f;
        break;
      default:
        break;
    }
    it = f >= 1.0 ? running_.erase(it) : it + 1;
  }
  return {};
}

}  // namespace marionette
