// Mirroring a pose across the character's sagittal plane: the pose of the joints on one side
// copied onto their partners on the other side.
//
// Partners are found by name: "left" <-> "right" in any case ("left_knee", "LeftArm"), and the
// one-letter forms "l_" / "r_" at the start, "_l" / "_r" or ".l" / ".r" at the end, and a capital
// "L" / "R" before a capital or a digit at the start (BVH's "LHipJoint"). The sagittal plane's
// normal n is the mean direction from the right joints' rest centres to their left partners'.
//
// With M = I - 2 n n^T the reflection, the mirrored local rotation is M R M (every body frame is
// world-aligned at rest, skeleton.hpp, so M is the same in every parent frame), which is a
// rotation about M u by minus the angle:
//   revolute   q_to = -(M u_from . u_to) q_from        (the axes must be mirror images, +-)
//   prismatic  q_to =  (M u_from . u_to) q_from
//   spherical  r_to = -M r_from                          (rotation vectors)
// then clamped into the partner's limits. Joints without a partner (the spine) keep their values.
#pragma once

#include <string>
#include <vector>

#include "marionette/kinematics/skeleton.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette {

enum class MirrorDirection { kLeftToRight, kRightToLeft };

struct MirrorMap {
  struct Pair {
    int left = -1, right = -1;  // joint indices
    // revolute / prismatic: q_right = sign * q_left (and back); spherical: unused
    double sign = 1.0;
  };
  std::vector<Pair> pairs;
  Vec3 normal{1.0, 0.0, 0.0};  // unit, from the right side toward the left, world
  // Partners by name whose joints cannot be mirrored (different types, axes not mirror
  // images), one line each.
  std::vector<std::string> skipped;
};

// The partner name of `name` ("left_knee" -> "right_knee"), and whether `name` is the left one;
// "" if the name has no side.
std::string mirror_name(const std::string& name, bool* is_left = nullptr);

// The pairs of `skeleton`; an error ("... has no left/right joint names") when there are none.
Result<MirrorMap> make_mirror_map(const Skeleton& skeleton);

// Copies one side's joint values in `q` onto the other side, mirrored, clamped into the limits.
void mirror_pose(const Skeleton& skeleton, const MirrorMap& map, MirrorDirection direction,
                 std::vector<double>& q);

}  // namespace marionette
