// Forward kinematics: world_from_body[i] = world_from_body[parent(i)] * parent_from_body_i(q), root
// to tip in one loop over the topologically ordered joints.
//
// parent_from_body_i(q) = translate(offset_i) * motion_i(q), where offset_i = c_i - c_parent and
//   revolute   motion = rotate(u_i, q)              axis_world = R_parent u_i
//   prismatic  motion = translate(q u_i)            axis_world = R_parent u_i
//   spherical  motion = rotate(exp(r))              axes_world = R_parent J_l(r) e_k, k = x, y, z
//   free       motion = translate(t) rotate(exp(r)) axes_world = R_parent e_k, then as spherical
// The DOF axes are what the Jacobians need (jacobian.cpp).
#include <algorithm>
#include <cassert>

#include "marionette/kinematics/pose.hpp"

namespace marionette {

Pose::Pose(const Skeleton& skeleton)
    : q(static_cast<std::size_t>(skeleton.dof_count()), 0.0),
      world_from_body(static_cast<std::size_t>(skeleton.link_count())),
      dof_axis_world(static_cast<std::size_t>(skeleton.dof_count())) {
  clamp_to_limits(skeleton, q);
  forward_kinematics(skeleton, *this);
}

namespace {

// world.rotation = parent * rotate(kSign e_kAxis, angle), written out: one column stays, two
// change, 12 multiplications instead of a 3x3 product; the world axis is the column that stays
// (times the sign). The plane turned is (e_a, e_b): e_a -> c e_a + s e_b.
template <int kAxis, int kSign>
inline void rotate_aligned(const Mat3& parent, double s, double c, Mat3& out, Vec3& axis_world) {
  constexpr int a = (kAxis + 1) % 3, b = (kAxis + 2) % 3;
  if constexpr (kSign < 0) s = -s;  // a negative axis turns the other way
  out[kAxis] = parent[kAxis];
  out[a] = c * parent[a] + s * parent[b];
  out[b] = c * parent[b] - s * parent[a];
  axis_world = kSign < 0 ? -parent[kAxis] : parent[kAxis];
}

// rotate(u, angle) = c I + s [u]x + (1 - c) u u^T for a unit axis u, column-major
inline Mat3 rotation_matrix(const Vec3& u, double s, double c) {
  const double t = 1.0 - c;
  return Mat3(c + t * u.x * u.x, t * u.x * u.y + s * u.z, t * u.x * u.z - s * u.y,   // column 0
              t * u.x * u.y - s * u.z, c + t * u.y * u.y, t * u.y * u.z + s * u.x,   // column 1
              t * u.x * u.z + s * u.y, t * u.y * u.z - s * u.x, c + t * u.z * u.z);  // column 2
}

}  // namespace

void forward_kinematics(const Skeleton& skeleton, Pose& pose) {
  const int n = skeleton.joint_count();
  assert(static_cast<int>(pose.q.size()) == skeleton.dof_count());
  pose.world_from_body.resize(static_cast<std::size_t>(n));
  pose.dof_axis_world.resize(static_cast<std::size_t>(skeleton.dof_count()));
  const double* q = pose.q.data();
  Rigid* world_from_body = pose.world_from_body.data();
  Vec3* axis_world = pose.dof_axis_world.data();
  // the skeleton's arrays as raw pointers, so the loop below reloads nothing after its stores
  const int* parents = skeleton.parents().data();
  const JointType* types = skeleton.joint_types().data();
  const Vec3* offsets = skeleton.offsets_in_parent().data();
  const int* dof_offsets = skeleton.dof_offsets().data();
  const signed char* aligned = skeleton.aligned_axes().data();
  const signed char* offset_axes = skeleton.offset_axes().data();

  // joint i placed after its parent's frame (inlined at both calls below: the root's, then the
  // loop's, which so needs no test for the root)
  const auto place = [&](int i, const Rigid& parent) __attribute__((always_inline)) {
    Rigid& world = world_from_body[i];
    const int k = dof_offsets[i];
    // joint origin in the world, and its rotation before the joint's own motion; a zero offset
    // (joints sharing a centre) or one along a body axis needs no full rotation of it
    const int offset_axis = offset_axes[i];
    if (offset_axis == 0) {
      world.translation = parent.translation;
    } else if (offset_axis > 0) {
      // the one nonzero component is the sum of the three
      const Vec3& o = offsets[i];
      world.translation = parent.translation + (o.x + o.y + o.z) * parent.rotation[offset_axis - 1];
    } else {
      world.translation = parent.apply(offsets[i]);
    }
    switch (types[i]) {
      case JointType::kRevolute: {
        double s, c;
        sin_cos(q[k], s, c);
        // axis +-e_a (aligned_axis +-(a + 1)) takes the written-out path
        switch (aligned[i]) {
          case 1:
            rotate_aligned<0, 1>(parent.rotation, s, c, world.rotation, axis_world[k]);
            break;
          case 2:
            rotate_aligned<1, 1>(parent.rotation, s, c, world.rotation, axis_world[k]);
            break;
          case 3:
            rotate_aligned<2, 1>(parent.rotation, s, c, world.rotation, axis_world[k]);
            break;
          case -1:
            rotate_aligned<0, -1>(parent.rotation, s, c, world.rotation, axis_world[k]);
            break;
          case -2:
            rotate_aligned<1, -1>(parent.rotation, s, c, world.rotation, axis_world[k]);
            break;
          case -3:
            rotate_aligned<2, -1>(parent.rotation, s, c, world.rotation, axis_world[k]);
            break;
          default:
            world.rotation = parent.rotation * rotation_matrix(skeleton.axis(i), s, c);
            axis_world[k] = parent.rotation * skeleton.axis(i);
            break;
        }
        break;
      }
      case JointType::kPrismatic: {
        const Vec3 axis = parent.rotation * skeleton.axis(i);
        axis_world[k] = axis;
        world.translation += q[k] * axis;
        world.rotation = parent.rotation;
        break;
      }
      case JointType::kFree:
        for (int a = 0; a < 3; ++a) {
          const Vec3& axis = parent.rotation[a];  // column a: parent's e_a in world
          axis_world[k + a] = axis;
          world.translation += q[k + a] * axis;
        }
        [[fallthrough]];
      case JointType::kSpherical: {
        const int kr = types[i] == JointType::kFree ? k + 3 : k;
        const Vec3 r(q[kr], q[kr + 1], q[kr + 2]);
        const Mat3 axes = parent.rotation * so3_left_jacobian(r);
        for (int a = 0; a < 3; ++a) axis_world[kr + a] = axes[a];
        world.rotation = parent.rotation * exp_so3(r);
        break;
      }
      case JointType::kFixed:
        world.rotation = parent.rotation;
        break;
    }
  };
  // joint 0 is the root, the only joint without a parent
  if (n > 0) place(0, Rigid());
  for (int i = 1; i < n; ++i) place(i, world_from_body[parents[i]]);
}

bool clamp_to_limits(const Skeleton& skeleton, std::vector<double>& q) {
  bool changed = false;
  for (int k : skeleton.limited_dofs()) {
    const double c = std::clamp(q[k], skeleton.lower(k), skeleton.upper(k));
    if (c != q[k]) q[k] = c, changed = true;
  }
  return changed;
}

void recentre_rotations(const Skeleton& skeleton, std::vector<double>& q) {
  for (int i : skeleton.rotation_vector_joints()) {
    const JointType t = skeleton.joint_type(i);
    const int k = skeleton.dof_offset(i) + (t == JointType::kFree ? 3 : 0);
    const Vec3 r = recentre_rotation_vector(Vec3(q[k], q[k + 1], q[k + 2]));
    // the same rotation, but not if it would take a limited component outside its limits (the
    // limits are on the components, so the longer vector is the only one the limits allow)
    bool inside = true;
    for (int c = 0; c < 3; ++c)
      inside = inside && r[c] >= skeleton.lower(k + c) && r[c] <= skeleton.upper(k + c);
    if (inside) q[k] = r.x, q[k + 1] = r.y, q[k + 2] = r.z;
  }
}

Vec3 link_com_world(const Skeleton& skeleton, const Pose& pose, int link) {
  return pose.world_from_body[link].apply(skeleton.link(link).com_body);
}

Vec3 center_of_mass(const Skeleton& skeleton, const Pose& pose) {
  const double total = skeleton.total_mass();
  if (!(total > 0.0)) return pose.world_from_body[0].translation;
  Vec3 sum(0.0);
  for (int i = 0; i < skeleton.link_count(); ++i)
    sum += skeleton.link(i).mass * link_com_world(skeleton, pose, i);
  return sum / total;
}

}  // namespace marionette
