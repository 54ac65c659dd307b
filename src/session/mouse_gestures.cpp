// The posing session's mouse gestures: orbit, pan and zoom; pins added, selected, dragged in the
// drag plane and removed by a right-click; joints selected and posed by hand.
#include "marionette/session/mouse_gestures.hpp"

#include <cmath>

#include "marionette/session/joint_drag.hpp"

namespace marionette {

MouseGestures::MouseGestures() = default;
MouseGestures::~MouseGestures() = default;
MouseGestures::MouseGestures(MouseGestures&&) noexcept = default;
MouseGestures& MouseGestures::operator=(MouseGestures&&) noexcept = default;

DragPlane drag_plane(const OrbitCamera& camera, const Vec3& target) {
  return {target, camera.forward()};
}

int joint_for_link(const Skeleton& skeleton, int link) {
  for (int j = link; j >= 0; j = skeleton.parent(j))
    if (skeleton.joint_type(j) != JointType::kFixed) return j;
  return -1;
}

int MouseGestures::posed_joint() const {
  return gesture_ == Gesture::kDragJoint && joint_drag_ ? joint_drag_->joint() : -1;
}

void MouseGestures::mouse_down(GestureTarget& target, MouseButton button, const Vec2& pixel,
                               const Modifiers& modifiers) {
  if (gesture_ != Gesture::kNone) return;  // one gesture at a time
  close_drag_edit(target);                 // a drag that ended without its release
  gesture_button_ = button;
  modifiers_ = modifiers;
  press_pixel_ = last_pixel_ = pixel;
  if (button == MouseButton::kMiddle || modifiers.shift) {
    gesture_ = Gesture::kPan;
    return;
  }
  // a pin's marker: never an orbit
  if (target.pins_shown()) {
    const int pin = target.pin_at(pixel);
    if (pin >= 0) {
      gesture_pin_ = pin;
      if (!target.pins_editable()) {
        gesture_ = Gesture::kHold;
      } else if (button == MouseButton::kLeft) {
        gesture_ = Gesture::kPendingPin;
        target.select_pin(pin);
      } else {
        gesture_ = Gesture::kPendingPinRemove;
      }
      return;
    }
  }
  // a joint: its ring, the selected one's limit arc, or Ctrl on its link
  if (button == MouseButton::kLeft && target.joints_posable()) {
    int joint = target.joint_at(pixel), arc = -1;
    if (joint < 0 && target.selected_joint() >= 0) {
      arc = target.selected_arc_at(pixel);
      if (arc >= 0) joint = target.selected_joint();
    }
    if (joint < 0 && modifiers.ctrl) {
      const PickHit hit = target.pick_at(pixel);
      if (hit.hit()) joint = joint_for_link(target.skeleton(), hit.link);
    }
    if (joint >= 0) {
      gesture_ = Gesture::kPendingJoint;
      gesture_joint_ = joint;
      gesture_arc_ = arc;
      target.select_joint(joint);
      return;
    }
  }
  // the body: a new pin, dragged
  if (button == MouseButton::kLeft && target.pins_editable()) {
    const PickHit hit = target.pick_at(pixel);
    if (hit.hit()) {
      open_drag_edit(target);  // the new pin and its drag: one edit
      target.add_pin({hit.link, hit.p_body, hit.p_world});
      target.select_pin(target.pin_count() - 1);
      start_drag(target, target.pin_count() - 1, pixel);
      return;
    }
  }
  gesture_ = Gesture::kOrbit;
}

void MouseGestures::drag_plane(GestureTarget& target, int pin, const Ray& grab, Vec3& point,
                               Vec3& normal) {
  // a planar mechanism: its plane of motion through the pin's point, unless seen edge-on
  Vec3 axis;
  if (target.motion_plane(axis) && std::abs(dot(grab.direction, axis)) >= kMinPlaneCosine) {
    point = target.pin_point(pin);
    normal = axis;
    return;
  }
  const DragPlane facing = ::marionette::drag_plane(target.camera(), target.pin_target(pin));
  point = facing.point;
  normal = facing.normal;
}

void MouseGestures::start_drag(GestureTarget& target, int pin, const Vec2& grab_pixel) {
  gesture_ = Gesture::kDragPin;
  gesture_pin_ = pin;
  const Ray grab_ray = pixel_ray(target.camera(), target.viewport(), grab_pixel);
  drag_plane(target, pin, grab_ray, drag_plane_point_, drag_plane_normal_);
  // keep the target where it is relative to the grab point, so it does not jump to the cursor
  Vec3 grab;
  if (intersect_plane(grab_ray, drag_plane_point_, drag_plane_normal_, grab))
    drag_offset_ = target.pin_target(pin) - grab;
  else
    drag_offset_ = Vec3(0.0);
  drag_offset_ -= dot(drag_offset_, drag_plane_normal_) * drag_plane_normal_;
  target.drag_started(pin);
}

void MouseGestures::start_joint_drag(GestureTarget& target) {
  open_drag_edit(target);  // the whole drag: one edit
  target.begin_joint_pose();
  joint_drag_ =
      std::make_unique<JointDrag>(target.skeleton(), target.pose(), target.camera(),
                                  target.viewport(), gesture_joint_, press_pixel_, gesture_arc_);
  gesture_ = Gesture::kDragJoint;
}

void MouseGestures::orbit_by(GestureTarget& target, const Vec2& delta) {
  OrbitCamera& camera = target.camera();
  // the eye stays above the floor unless Ctrl or Alt was held at the press
  const bool free = modifiers_.ctrl || modifiers_.alt;
  orbit(camera, delta, free ? -OrbitCamera::kMaxPitch : floor_pitch(camera));
}

void MouseGestures::mouse_move(GestureTarget& target, const Vec2& pixel) {
  const Vec2 delta = pixel - last_pixel_;
  last_pixel_ = pixel;
  const bool moved = glm::length(pixel - press_pixel_) > kClickSlop;
  switch (gesture_) {
    case Gesture::kNone:
      update_hover(target, pixel);
      break;
    case Gesture::kPendingPin:
      if (moved) {
        open_drag_edit(target);
        start_drag(target, gesture_pin_, press_pixel_);
        mouse_move(target, pixel);  // now as a drag, from the press point
      }
      break;
    case Gesture::kPendingPinRemove:
    case Gesture::kHold:
      break;  // a press on a pin never orbits
    case Gesture::kDragPin: {
      Vec3 hit;
      if (intersect_plane(pixel_ray(target.camera(), target.viewport(), pixel), drag_plane_point_,
                          drag_plane_normal_, hit))
        target.move_pin_target(gesture_pin_, hit + drag_offset_);
      break;
    }
    case Gesture::kPendingJoint:
      if (moved) {
        start_joint_drag(target);
        mouse_move(target, pixel);
      }
      break;
    case Gesture::kDragJoint: {
      std::vector<double> q = target.pose().q;
      joint_drag_->drag_to(target.skeleton(), target.pose(), target.camera(), target.viewport(),
                           pixel, q);
      target.set_joint_values(q);
      break;
    }
    case Gesture::kOrbit:
      orbit_by(target, delta);
      break;
    case Gesture::kPan:
      pan(target.camera(), target.viewport(), delta);
      break;
  }
}

void MouseGestures::mouse_up(GestureTarget& target, MouseButton button, const Vec2& pixel) {
  if (gesture_ == Gesture::kNone || button != gesture_button_) {
    if (gesture_ == Gesture::kNone) close_drag_edit(target);  // the drag was cut short
    return;
  }
  if (pixel != last_pixel_) mouse_move(target, pixel);
  const bool click = glm::length(pixel - press_pixel_) <= kClickSlop;
  switch (gesture_) {
    case Gesture::kPendingPinRemove:
      if (click) {
        target.checkpoint();
        target.remove_pin(gesture_pin_);
      }
      break;
    case Gesture::kDragJoint:
      target.end_joint_pose();
      joint_drag_.reset();
      break;
    case Gesture::kOrbit:
      // a left click on empty space clears the selection
      if (click && gesture_button_ == MouseButton::kLeft) {
        target.select_joint(-1);
        target.select_pin(-1);
      }
      break;
    default:
      break;
  }
  if (gesture_ == Gesture::kDragPin) target.drag_ended(gesture_pin_);
  close_drag_edit(target);
  gesture_ = Gesture::kNone;
  update_hover(target, pixel);
}

void MouseGestures::scroll(GestureTarget& target, double wheel_steps) {
  const double size = target.character_size();
  OrbitCamera& camera = target.camera();
  // zooming out does not take an eye that was above the floor below it
  const bool above = camera.pitch >= floor_pitch(camera);
  zoom(camera, wheel_steps, kMinZoomDistance * size, kMaxZoomDistance * size);
  if (above) keep_eye_above_floor(camera);
}

void MouseGestures::cancel() {
  gesture_ = Gesture::kNone;
  joint_drag_.reset();
}

void MouseGestures::reset() {
  cancel();
  clear_hover();
  drag_edit_open_ = false;
}

void MouseGestures::pin_removed(int index) {
  const bool on_pin = gesture_ == Gesture::kDragPin || gesture_ == Gesture::kPendingPin ||
                      gesture_ == Gesture::kPendingPinRemove || gesture_ == Gesture::kHold;
  if (gesture_pin_ == index && on_pin)
    gesture_ = Gesture::kNone;
  else if (gesture_pin_ > index)
    --gesture_pin_;
  hovered_pin_ = -1;
}

void MouseGestures::pins_cleared() {
  if (gesture_ == Gesture::kDragPin || gesture_ == Gesture::kPendingPin ||
      gesture_ == Gesture::kPendingPinRemove || gesture_ == Gesture::kHold)
    gesture_ = Gesture::kNone;
  hovered_pin_ = -1;
}

void MouseGestures::open_drag_edit(GestureTarget& target) {
  target.begin_edit();
  target.checkpoint();
  drag_edit_open_ = true;
}

void MouseGestures::close_drag_edit(GestureTarget& target) {
  if (!drag_edit_open_) return;
  drag_edit_open_ = false;
  target.end_edit();
}

void MouseGestures::update_hover(const GestureTarget& target, const Vec2& pixel) {
  hovered_link_ = hovered_pin_ = hovered_joint_ = -1;
  if (target.pins_shown()) hovered_pin_ = target.pin_at(pixel);
  if (hovered_pin_ < 0 && target.joints_posable()) hovered_joint_ = target.joint_at(pixel);
  if (hovered_pin_ < 0 && hovered_joint_ < 0 && target.pins_shown())
    hovered_link_ = target.pick_at(pixel).link;
}

}  // namespace marionette
