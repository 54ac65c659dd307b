// Pose: the changing state of a character (joint values q and what forward kinematics derives).
//
// Functions take (const Skeleton&, Pose&): the skeleton never changes, the pose changes every
// frame. A keyframe is just a saved q.
#pragma once

#include <vector>

#include "marionette/kinematics/skeleton.hpp"

namespace marionette {

struct Pose {
  std::vector<double> q;  // DOF vector, see skeleton.hpp for the meaning per type
  // outputs of forward_kinematics:
  std::vector<Rigid> world_from_body;  // per link
  std::vector<Vec3> dof_axis_world;    // per DOF: rotation axis or translation direction, world

  Pose() = default;
  // The rest pose (q = 0, clamped into the joint limits), with forward kinematics done.
  explicit Pose(const Skeleton& skeleton);
};

// Body-to-world transforms root to tip in one forward loop, and the world DOF axes.
// world_from_body[i] = world_from_body[parent(i)] * parent_from_body_i(q).
void forward_kinematics(const Skeleton& skeleton, Pose& pose);

// Clamps q into the joint limits; returns true if anything changed.
bool clamp_to_limits(const Skeleton& skeleton, std::vector<double>& q);

// Re-centres the rotation vectors of spherical and free joints to |r| <= pi (same rotations).
void recentre_rotations(const Skeleton& skeleton, std::vector<double>& q);

// World position of body point p_body of `link`.
inline Vec3 point_world(const Pose& pose, int link, const Vec3& p_body) {
  return pose.world_from_body[link].apply(p_body);
}

// World positions of each link's centre of mass, and of the whole body (mass-weighted mean; the
// root's origin if the skeleton is massless).
Vec3 link_com_world(const Skeleton& skeleton, const Pose& pose, int link);
Vec3 center_of_mass(const Skeleton& skeleton, const Pose& pose);

}  // namespace marionette
