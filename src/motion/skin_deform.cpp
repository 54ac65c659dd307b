// Linear blend skinning on the CPU (eq. 4); see skin.hpp.
//   p' = p + sum_b w_b (T_b p - p)            (= sum_b w_b T_b p, as the weights sum to 1; this
//                                              form gives back p exactly where every T_b = I)
//   n' = normalize(cof(M) n), M = sum_b w_b R_b, cof(M) = [m1 x m2, m2 x m0, m0 x m1] (columns)
#include <cmath>

#include "marionette/motion/skin.hpp"

namespace marionette {
void skin_bone_transforms(const Skeleton& skeleton, const Pose& pose, std::vector<Rigid>& bones) {
  const int n = skeleton.link_count();
  bones.resize(static_cast<std::size_t>(n));
  for (int b = 0; b < n; ++b) {
    // world_from_body * inverse(translate(c_b))
    const Rigid& w = pose.world_from_body[static_cast<std::size_t>(b)];
    bones[static_cast<std::size_t>(b)] = {w.rotation,
                                          w.translation - w.rotation * skeleton.center(b)};
  }
}

Vec3 skin_position(const SkinMesh& skin, std::span<const Rigid> bones, std::size_t v) {
  const Vec3& p = skin.positions[v];
  Vec3 moved(0.0);
  for (int k = 0; k < kSkinInfluences; ++k) {
    const double w = skin.weights[v][static_cast<std::size_t>(k)];
    if (w == 0.0) continue;
    const Rigid& t = bones[static_cast<std::size_t>(skin.bones[v][static_cast<std::size_t>(k)])];
    moved += w * (t.apply(p) - p);
  }
  return p + moved;
}

void skin_vertices(const SkinMesh& skin, std::span<const Rigid> bones, std::vector<Vec3>& positions,
                   std::vector<Vec3>* normals) {
  const std::size_t n = skin.vertex_count();
  positions.resize(n);
  if (normals) normals->resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    positions[v] = skin_position(skin, bones, v);
    if (normals) {
      Mat3 m(0.0);
      for (int k = 0; k < kSkinInfluences; ++k) {
        const double w = skin.weights[v][static_cast<std::size_t>(k)];
        if (w == 0.0) continue;
        m += w *
             bones[static_cast<std::size_t>(skin.bones[v][static_cast<std::size_t>(k)])].rotation;
      }
      const Mat3 cof(cross(m[1], m[2]), cross(m[2], m[0]), cross(m[0], m[1]));
      const Vec3 nn = cof * skin.normals[v];
      const double l = norm(nn);
      (*normals)[v] = l > 0.0 ? nn / l : skin.normals[v];
    }
  }
}

bool is_rigid_shape(const SkinMesh& skin, int link, int shape) {
  for (const auto& s : skin.rigid_shapes)
    if (s[0] == link && s[1] == shape) return true;
  return false;
}

}  // namespace marionette
