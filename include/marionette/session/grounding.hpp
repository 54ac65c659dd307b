// Grounding: a standing character's feet held on the floor.
//
// A character stands when its root is a free joint and it has at least two legs (find_legs,
// walk.hpp: leaf links whose rest tips are near the floor): the humanoid, the bug, most BVH
// figures. Planting its feet gives each foot held pins where it is now: a flat foot (one with a
// sole) at the middle of its sole's heel edge and of its toe edge, so it neither slides nor turns
// on the floor; a point foot (the bug's tips) at its tip. Every target is on the floor (z = 0),
// below where the foot is: a foot the pose has lifted (an animation's step) is taken down to it.
// Those pins make the support polygon that balance keeps the centre of mass in (balance.hpp).
#pragma once

#include <vector>

#include "marionette/kinematics/constraints.hpp"
#include "marionette/kinematics/pose.hpp"

namespace marionette {

// Whether the character stands (a free root and two or more legs).
bool is_standing(const Skeleton& skeleton);

// Held pins on the feet where the pose has them (none for a character that does not stand).
std::vector<Pin> foot_pins(const Skeleton& skeleton, const Pose& pose);

// Whether the pin is on a foot's link (a leg's last link).
bool on_a_foot(const Skeleton& skeleton, const Pin& pin);

}  // namespace marionette
