// The frames a user sees and gives: a URDF robot's link frames, at Marionette's interface.
//
// Marionette's rest body frames are world-aligned at each joint centre (skeleton.hpp); a URDF
// link frame has the same origin but is rotated from it by the link's rest world rotation
//   R_i = Model::body_from_frame[i]   (identity when the model has no such frames),
// so for link i at any pose
//   p_body = R_i p_frame,   world_from_frame = world_from_body * [R_i | 0],
// and a wanted world orientation of the link frame, R_wf, is the body orientation R_wf R_i^T.
// world_from_frame is what Pinocchio's oMf, tf and KDL print for the link. Every command that
// prints a link's transform or reads a body point (--pin, --hold) or an orientation (--orient)
// goes through these functions.
#pragma once

#include "marionette/formats/model.hpp"
#include "marionette/kinematics/pose.hpp"

namespace marionette {

// R_i: the rotation from link i's user frame into its body frame.
Mat3 body_from_frame(const Model& model, int link);

// A point given in link i's user frame, in its body frame (what pins and solvers use).
Vec3 body_point_from_frame(const Model& model, int link, const Vec3& p_frame);

// A body point of link i in its user frame (what the state JSON and the CLI print).
Vec3 frame_point_from_body(const Model& model, int link, const Vec3& p_body);

// The world transform of link i's user frame at `pose` (forward kinematics current).
Rigid world_from_frame(const Model& model, const Pose& pose, int link);

// The body's world rotation that puts link i's user frame at world rotation `world_from_frame`.
Mat3 body_rotation_for_frame(const Model& model, int link, const Mat3& world_from_frame);

}  // namespace marionette
