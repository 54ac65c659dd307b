// The posing session's pins: the user's IK targets, held in the character's solver constraints
// (character.hpp). Removing and moving them, the world points they reach, the one whose marker is
// under a pixel, and making them hold the pose the character has. The callers refresh the
// character's residual after a change.
#pragma once

#include <vector>

#include "marionette/kinematics/constraints.hpp"
#include "marionette/kinematics/pose.hpp"
#include "marionette/view/camera.hpp"

namespace marionette {

// The world point where the pin's body point is in `pose`.
Vec3 pin_reached(const Pose& pose, const Pin& pin);

// Removes pin `index`; false if there is no such pin.
bool erase_pin(std::vector<Pin>& pins, int index);

// Moves pin `index`'s target; false if there is no such pin.
bool move_pin_target(std::vector<Pin>& pins, int index, const Vec3& target);

// The pin whose marker (its target or its reached point) projects nearest `pixel`, within
// `radius` pixels, or -1. Markers behind the camera do not count.
int pin_near_pixel(const std::vector<Pin>& pins, const Pose& pose, const OrbitCamera& camera,
                   const Viewport& viewport, const Vec2& pixel, double radius);

// Moves every target to where its body point now is, so the pins hold the pose instead of
// pulling it back.
void hold_pins_at_pose(std::vector<Pin>& pins, const Pose& pose);

}  // namespace marionette
