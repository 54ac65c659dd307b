// Analytic Jacobians of world points and of the centre of mass with respect to q.
//
// Column k of the Jacobian of a world point p on link i, for a DOF k of an ancestor joint j of i
// (or of i itself), with a_k = pose.dof_axis_world[k] and o_j the world joint origin:
//   rotational DOF     J_k = a_k x (p - o_j)      (assignment: J = u_j x (p - c_j))
//   translational DOF  J_k = a_k
// and J_k = 0 for DOFs that do not move link i. The centre-of-mass Jacobian is the mass-weighted
// mean of the link-COM Jacobians, computed in O(N) from subtree mass moments:
//   rotational   Jcom_k = a_k x (S_j - M_j o_j) / M,  translational  Jcom_k = a_k M_j / M,
// with M_j and S_j the mass and the first mass moment (sum m_i p_i) of the subtree rooted at j.
//
// Layout: Jacobians are 3 x N row-major (row 0 is x), N = skeleton.dof_count(). All functions
// need forward_kinematics(skeleton, pose) to have run for the pose's current q.
#pragma once

#include <vector>

#include "marionette/kinematics/pose.hpp"
#include "marionette/numerics/linalg.hpp"

namespace marionette {

// Writes the 3 x N Jacobian of point p_body on `link` into out (3 * N doubles, fully written).
void point_jacobian(const Skeleton& skeleton, const Pose& pose, int link, const Vec3& p_body,
                    double* out);
Matrix point_jacobian(const Skeleton& skeleton, const Pose& pose, int link, const Vec3& p_body);
// The same, and writes the six distinct entries g00 g01 g02 g11 g12 g22 of J J^T into gram (the
// IK step's one-pin system, summed while the columns are made).
void point_jacobian(const Skeleton& skeleton, const Pose& pose, int link, const Vec3& p_body,
                    double* out, double* gram);

// Writes the 3 x N angular Jacobian of `link` (d omega / dq, world frame) into out: column k is
// a_k for a rotational DOF of an ancestor joint, 0 for translational and unrelated DOF.
void angular_jacobian(const Skeleton& skeleton, const Pose& pose, int link, double* out);

// Scratch for com_jacobian: subtree mass moments, sized on first use.
struct ComScratch {
  std::vector<Vec3> moment;    // S_j
  std::vector<double> mass;    // M_j
  std::vector<double> rows_z;  // a full 3 x N COM Jacobian when only some rows are wanted
};

// Writes the 3 x N Jacobian of the whole-body centre of mass into out (3 * N doubles); returns the
// centre of mass. A massless skeleton has a zero Jacobian.
Vec3 com_jacobian(const Skeleton& skeleton, const Pose& pose, ComScratch& scratch, double* out);
Matrix com_jacobian(const Skeleton& skeleton, const Pose& pose);

}  // namespace marionette
