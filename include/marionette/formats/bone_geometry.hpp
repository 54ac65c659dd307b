// Bone-segment geometry for skeletons that carry none (BVH files, URDF links drawn with meshes).
//
// A link gets one capsule from its joint centre to each child's joint centre, in its body frame
// (world-aligned at rest, so the capsule runs from 0 to c_child - c_joint), and a sphere at its
// joint when it has no children (so leaves stay visible and pickable). Every bone has the same
// radius, scaled to the skeleton's size, except that short bones get thinner so a bone is never
// fatter than kMaxRadiusPerLength of its length. Children at the joint's own centre get no bone.
#pragma once

#include <span>
#include <vector>

#include "marionette/kinematics/skeleton.hpp"

namespace marionette {

struct BoneStyle {
  double radius_fraction = 0.015;           // bone radius / extent of the joint centres
  Vec3 color{0.86, 0.80, 0.66};             // RGB in [0, 1]: a bone-ivory that reads on any floor
  static constexpr double kMinSize = 0.01;  // metres: the size of a skeleton whose joints coincide
  static constexpr double kMaxRadiusPerLength = 0.3;
};

// The bone radius for a skeleton: radius_fraction times the diagonal of the box around its rest
// joint centres (at least BoneStyle::kMinSize).
double bone_radius(std::span<const JointDesc> joints, const BoneStyle& style = {});

// Adds bones to the links of the joints listed in `links` (indices into `joints`, whose parents
// must already be set). Returns the number of shapes added.
int add_bone_geometry(std::vector<JointDesc>& joints, std::span<const int> links,
                      const BoneStyle& style = {});

// Adds bones to every link that has no shapes yet. Returns the number of shapes added.
int add_bone_geometry(std::vector<JointDesc>& joints, const BoneStyle& style = {});

}  // namespace marionette
