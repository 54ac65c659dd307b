// Why a pin misses its target: what the panel says beside a pin's error.
//
// A pin whose point is more than a tolerance from its target is out of reach (no motion of any
// DOF brings it closer: its chain points straight at the target), at a joint limit (a motion
// would, but only past a limit), held back (it would, but only by moving a held constraint), in
// conflict (a held pin that other held constraints keep from its target: they share the error),
// or still moving. Each test is first order at the current pose: the share of the error that the
// best small step allowed could still remove (reducible_share), against kStuckShare.
#pragma once

#include <span>

#include "marionette/kinematics/constraints.hpp"

namespace marionette {

enum class PinMiss { kNone, kMoving, kOutOfReach, kJointLimit, kHeldBack, kHeldConflict };

// "out of reach", "at a joint limit", "held by another pin", "held pins conflict", "moving"
// ("" for kNone).
const char* pin_miss_text(PinMiss miss);

// A reducible share below this means stuck.
constexpr double kStuckShare = 0.05;

// The share of the pulled constraints' error (of c) that a first-order step could still remove
// without moving any held row: over the DOF not stopped at a limit they would cross (`limits`) or
// over all of them. ~0 where the pulled constraints are as close as the held ones and the limits
// allow, 1 where nothing holds them back; 0 without pulled error.
double reducible_share(const Skeleton& skeleton, const Pose& pose, const Constraints& c,
                       std::span<const double> weights, bool limits);

// Why pin `index` of c misses its target by more than `tolerance` metres (kNone if it does not).
// Needs forward kinematics current for the pose.
PinMiss diagnose_pin(const Skeleton& skeleton, const Pose& pose, const Constraints& c,
                     std::span<const double> weights, int index, double tolerance);

}  // namespace marionette
