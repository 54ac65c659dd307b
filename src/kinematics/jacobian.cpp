// Analytic point and centre-of-mass Jacobians; the formulas are in jacobian.hpp.
#include "marionette/kinematics/jacobian.hpp"

#include <algorithm>

namespace marionette {

namespace {

// point_jacobian, and with kGram the six distinct entries of J J^T summed column by column as the
// columns are made (they are in registers then; a second pass would reload all of J)
template <bool kGram>
void point_jacobian_impl(const Skeleton& skeleton, const Pose& pose, int link, const Vec3& p_body,
                         double* out, double* gram) {
  const int n = skeleton.dof_count();
  // raw arrays, so the loop below reloads nothing after its stores
  const int* parent = skeleton.parents().data();
  const int* dof_offset = skeleton.dof_offsets().data();
  const Rigid* world = pose.world_from_body.data();
  const Vec3* axis = pose.dof_axis_world.data();
  double* row_x = out;
  double* row_y = out + n;
  double* row_z = out + 2 * n;
  double g00 = 0.0, g01 = 0.0, g02 = 0.0, g11 = 0.0, g12 = 0.0, g22 = 0.0;
  const Vec3 p = world[link].apply(p_body);
  // the columns of DOF that do not move the link are zero: those after its own if its ancestors
  // are the joints before it (a serial chain up to it: the walk below writes all the others)
  if (skeleton.serial_up_to(link)) {
    const int end = dof_offset[link + 1];
    std::fill(row_x + end, row_x + n, 0.0);
    std::fill(row_y + end, row_y + n, 0.0);
    std::fill(row_z + end, row_z + n, 0.0);
  } else {
    std::fill(out, out + 3 * n, 0.0);
  }
  // walk the ancestors of the link, tip to root
  for (int j = link; j >= 0; j = parent[j]) {
    const Vec3 lever = p - world[j].translation;
    const int end = dof_offset[j + 1];
    for (int k = dof_offset[j]; k < end; ++k) {
      const Vec3 col = skeleton.dof_is_rotation(k) ? cross(axis[k], lever) : axis[k];
      row_x[k] = col.x;
      row_y[k] = col.y;
      row_z[k] = col.z;
      if constexpr (kGram) {
        g00 += col.x * col.x, g01 += col.x * col.y, g02 += col.x * col.z;
        g11 += col.y * col.y, g12 += col.y * col.z, g22 += col.z * col.z;
      }
    }
  }
  if constexpr (kGram) {
    gram[0] = g00, gram[1] = g01, gram[2] = g02;
    gram[3] = g11, gram[4] = g12, gram[5] = g22;
  }
}

}  // namespace

void point_jacobian(const Skeleton& skeleton, const Pose& pose, int link, const Vec3& p_body,
                    double* out) {
  point_jacobian_impl<false>(skeleton, pose, link, p_body, out, nullptr);
}

void point_jacobian(const Skeleton& skeleton, const Pose& pose, int link, const Vec3& p_body,
                    double* out, double* gram) {
  point_jacobian_impl<true>(skeleton, pose, link, p_body, out, gram);
}

void angular_jacobian(const Skeleton& skeleton, const Pose& pose, int link, double* out) {
  const int n = skeleton.dof_count();
  std::fill(out, out + 3 * n, 0.0);
  for (int j = link; j >= 0; j = skeleton.parent(j)) {
    const int end = skeleton.dof_offset(j) + skeleton.dof_count(j);
    for (int k = skeleton.dof_offset(j); k < end; ++k) {
      if (!skeleton.dof_is_rotation(k)) continue;
      const Vec3& a = pose.dof_axis_world[k];
      out[k] = a.x;
      out[n + k] = a.y;
      out[2 * n + k] = a.z;
    }
  }
}

Matrix point_jacobian(const Skeleton& skeleton, const Pose& pose, int link, const Vec3& p_body) {
  Matrix j(3, skeleton.dof_count());
  point_jacobian(skeleton, pose, link, p_body, j.data());
  return j;
}

Vec3 com_jacobian(const Skeleton& skeleton, const Pose& pose, ComScratch& scratch, double* out) {
  const int n = skeleton.dof_count();
  const int links = skeleton.link_count();
  std::fill(out, out + 3 * n, 0.0);
  scratch.moment.resize(static_cast<std::size_t>(links));
  scratch.mass.resize(static_cast<std::size_t>(links));

  // subtree mass and first moment, tip to root
  for (int i = 0; i < links; ++i) {
    scratch.mass[i] = skeleton.link(i).mass;
    scratch.moment[i] = scratch.mass[i] * link_com_world(skeleton, pose, i);
  }
  for (int i = links - 1; i > 0; --i) {
    const int p = skeleton.parent(i);
    scratch.mass[p] += scratch.mass[i];
    scratch.moment[p] += scratch.moment[i];
  }
  const double total = scratch.mass[0];
  if (!(total > 0.0)) return pose.world_from_body[0].translation;

  // one column per DOF from its joint's subtree
  const double inv_total = 1.0 / total;
  for (int k = 0; k < n; ++k) {
    const int j = skeleton.dof_joint(k);
    const Vec3& a = pose.dof_axis_world[k];
    const Vec3 col =
        skeleton.dof_is_rotation(k)
            ? cross(a, scratch.moment[j] - scratch.mass[j] * pose.world_from_body[j].translation)
            : scratch.mass[j] * a;
    out[k] = col.x * inv_total;
    out[n + k] = col.y * inv_total;
    out[2 * n + k] = col.z * inv_total;
  }
  return scratch.moment[0] * inv_total;
}

Matrix com_jacobian(const Skeleton& skeleton, const Pose& pose) {
  Matrix j(3, skeleton.dof_count());
  ComScratch scratch;
  com_jacobian(skeleton, pose, scratch, j.data());
  return j;
}

}  // namespace marionette
