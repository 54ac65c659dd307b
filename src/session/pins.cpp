// The posing session's pins: removal, moved targets, reached points and the marker under a pixel.
#include "marionette/session/pins.hpp"

namespace marionette {

Vec3 pin_reached(const Pose& pose, const Pin& pin) {
  return point_world(pose, pin.link, pin.p_body);
}

bool erase_pin(std::vector<Pin>& pins, int index) {
  if (index < 0 || index >= static_cast<int>(pins.size())) return false;
  pins.erase(pins.begin() + index);
  return true;
}

bool move_pin_target(std::vector<Pin>& pins, int index, const Vec3& target) {
  if (index < 0 || index >= static_cast<int>(pins.size())) return false;
  pins[static_cast<std::size_t>(index)].target = target;
  return true;
}

int pin_near_pixel(const std::vector<Pin>& pins, const Pose& pose, const OrbitCamera& camera,
                   const Viewport& viewport, const Vec2& pixel, double radius) {
  int best = -1;
  double best_distance = radius;
  for (int i = 0; i < static_cast<int>(pins.size()); ++i) {
    const Pin& pin = pins[static_cast<std::size_t>(i)];
    for (const Vec3& p : {pin.target, pin_reached(pose, pin)}) {
      const Projection proj = world_to_pixel(camera, viewport, p);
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

void hold_pins_at_pose(std::vector<Pin>& pins, const Pose& pose) {
  for (Pin& pin : pins) pin.target = pin_reached(pose, pin);
}

}  // namespace marionette
