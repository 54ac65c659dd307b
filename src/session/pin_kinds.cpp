// The window's held and pulled pins as drags change them (pin_kinds.hpp).
#include "marionette/session/pin_kinds.hpp"

namespace marionette {
namespace {

bool valid(const std::vector<Pin>& pins, int index) {
  return index >= 0 && index < static_cast<int>(pins.size());
}

}  // namespace

void PinKinds::drag_started(std::vector<Pin>& pins, int index) {
  if (!valid(pins, index)) return;
  Pin& pin = pins[static_cast<std::size_t>(index)];
  dragged_ = index;
  // a pin still settling from its last drag was held before it
  dragged_was_held_ = pin.held || settling_ == index;
  if (settling_ == index) settling_ = -1;
  pin.held = false;
}

void PinKinds::drag_ended(std::vector<Pin>& pins, int index) {
  if (index != dragged_ || !valid(pins, index)) {
    dragged_ = -1;
    return;
  }
  if (dragged_was_held_) settling_ = index;
  dragged_ = -1;
}

void PinKinds::update(std::vector<Pin>& pins, const Pose& pose) {
  if (!valid(pins, settling_)) {
    settling_ = -1;
    return;
  }
  Pin& pin = pins[static_cast<std::size_t>(settling_)];
  if (norm(point_world(pose, pin.link, pin.p_body) - pin.target) <= kSettled) {
    pin.held = true;
    settling_ = -1;
  }
}

bool PinKinds::toggle(std::vector<Pin>& pins, int index) {
  if (!valid(pins, index)) return false;
  // the pin being dragged stays pulled; the kind it returns to after the drag flips
  if (dragged_ == index) {
    dragged_was_held_ = !dragged_was_held_;
    return true;
  }
  // a settling pin counts as held: toggling makes it pulled for good
  Pin& pin = pins[static_cast<std::size_t>(index)];
  const bool held = pin.held || settling_ == index;
  pin.held = !held;
  if (settling_ == index) settling_ = -1;
  return true;
}

void PinKinds::pin_removed(int index) {
  const auto shift = [index](int& i) {
    if (i == index)
      i = -1;
    else if (i > index)
      --i;
  };
  shift(dragged_);
  shift(settling_);
}

void PinKinds::cleared() {
  dragged_ = settling_ = -1;
}

}  // namespace marionette
