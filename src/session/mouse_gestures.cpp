// The posing session's mouse gestures: orbit, pan and zoom, and pins added, dragged in the view
// plane and removed by a click.
#include "marionette/session/mouse_gestures.hpp"

#include <cmath>

namespace marionette {

void MouseGestures::mouse_down(GestureTarget& target, MouseButton button, const Vec2& pixel,
                               bool shift) {
  if (gesture_ != Gesture::kNone) return;  // one gesture at a time
  close_drag_edit(target);                 // a drag that ended without its release
  gesture_button_ = button;
  press_pixel_ = last_pixel_ = pixel;
  if (button == MouseButton::kMiddle || shift) {
    gesture_ = Gesture::kPan;
    return;
  }
  if (target.pins_editable()) {
    const int pin = target.pin_at(pixel);
    if (pin >= 0) {
      gesture_ = Gesture::kPendingPinClick;
      gesture_pin_ = pin;
      return;
    }
    if (button == MouseButton::kLeft) {
      const PickHit hit = target.pick_at(pixel);
      if (hit.hit()) {
        open_drag_edit(target);  // the new pin and its drag: one edit
        target.add_pin({hit.link, hit.p_body, hit.p_world});
        start_drag(target, target.pin_count() - 1, pixel);
        return;
      }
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
  point = target.pin_target(pin);
  normal = target.camera().forward();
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

void MouseGestures::mouse_move(GestureTarget& target, const Vec2& pixel) {
  const Vec2 delta = pixel - last_pixel_;
  last_pixel_ = pixel;
  switch (gesture_) {
    case Gesture::kNone:
      update_hover(target, pixel);
      break;
    case Gesture::kPendingPinClick:
      if (glm::length(pixel - press_pixel_) > kClickSlop) {
        if (gesture_button_ == MouseButton::kLeft) {
          open_drag_edit(target);
          start_drag(target, gesture_pin_, press_pixel_);
          mouse_move(target, pixel);  // now as a drag, from the press point
        } else {
          gesture_ = Gesture::kOrbit;
          orbit(target.camera(), pixel - press_pixel_);
        }
      }
      break;
    case Gesture::kDragPin: {
      Vec3 hit;
      if (intersect_plane(pixel_ray(target.camera(), target.viewport(), pixel), drag_plane_point_,
                          drag_plane_normal_, hit))
        target.move_pin_target(gesture_pin_, hit + drag_offset_);
      break;
    }
    case Gesture::kOrbit:
      orbit(target.camera(), delta);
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
  if (gesture_ == Gesture::kPendingPinClick) {
    target.checkpoint();
    target.remove_pin(gesture_pin_);
  }
  if (gesture_ == Gesture::kDragPin) target.drag_ended(gesture_pin_);
  close_drag_edit(target);
  gesture_ = Gesture::kNone;
  update_hover(target, pixel);
}

void MouseGestures::scroll(GestureTarget& target, double wheel_steps) {
  const double size = target.character_size();
  zoom(target.camera(), wheel_steps, kMinZoomDistance * size, kMaxZoomDistance * size);
}

void MouseGestures::reset() {
  cancel();
  clear_hover();
  drag_edit_open_ = false;
}

void MouseGestures::pin_removed(int index) {
  if (gesture_pin_ == index &&
      (gesture_ == Gesture::kDragPin || gesture_ == Gesture::kPendingPinClick))
    gesture_ = Gesture::kNone;
  else if (gesture_pin_ > index)
    --gesture_pin_;
  hovered_pin_ = -1;
}

void MouseGestures::pins_cleared() {
  if (gesture_ == Gesture::kDragPin || gesture_ == Gesture::kPendingPinClick)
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
  if (!target.pins_shown()) {
    hovered_link_ = hovered_pin_ = -1;
    return;
  }
  hovered_pin_ = target.pin_at(pixel);
  hovered_link_ = hovered_pin_ >= 0 ? -1 : target.pick_at(pixel).link;
}

}  // namespace marionette
