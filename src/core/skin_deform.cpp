// Linear blend skinning on the CPU (eq. 4) and picking on the skinned surface; see skin.hpp.
//   p' = p + sum_b w_b (T_b p - p)            (= sum_b w_b T_b p, as the weights sum to 1; this
//                                              form gives back p exactly where every T_b = I)
//   n' = normalize(cof(M) n), M = sum_b w_b R_b, cof(M) = [m1 x m2, m2 x m0, m0 x m1] (columns)
// Rays meet triangles by Moller-Trumbore.
#include <cmath>
#include <limits>

#include "marionette/skin.hpp"

namespace marionette {
namespace {

// |det| below this (metres^2 times the ray's unit length) counts as a ray parallel to a triangle.
constexpr double kParallelDet = 1e-18;

}  // namespace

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

void skin_vertices(const SkinMesh& skin, std::span<const Rigid> bones, std::vector<Vec3>& positions,
                   std::vector<Vec3>* normals) {
  const std::size_t n = skin.vertex_count();
  positions.resize(n);
  if (normals) normals->resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    const Vec3& p = skin.positions[v];
    Vec3 moved(0.0);
    Mat3 m(0.0);
    for (int k = 0; k < kSkinInfluences; ++k) {
      const double w = skin.weights[v][static_cast<std::size_t>(k)];
      if (w == 0.0) continue;
      const Rigid& t = bones[static_cast<std::size_t>(skin.bones[v][static_cast<std::size_t>(k)])];
      moved += w * (t.apply(p) - p);
      if (normals) m += w * t.rotation;
    }
    positions[v] = p + moved;
    if (normals) {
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

PickHit pick_skin(const SkinMesh& skin, const Skeleton& skeleton, std::span<const Vec3> positions,
                  const Pose& pose, const Ray& ray_world) {
  // the shapes drawn rigidly, where they are the nearest of all shapes
  PickHit rigid;
  if (!skin.rigid_shapes.empty()) {
    rigid = pick(skeleton, pose, ray_world);
    if (rigid.hit() && !is_rigid_shape(skin, rigid.link, rigid.shape)) rigid = PickHit{};
  }
  double best_t = std::numeric_limits<double>::infinity();
  std::size_t best_tri = 0;
  double best_u = 0.0, best_v = 0.0;
  const Vec3& o = ray_world.origin;
  const Vec3& d = ray_world.direction;
  for (std::size_t t = 0; t + 2 < skin.indices.size(); t += 3) {
    const Vec3& a = positions[skin.indices[t]];
    const Vec3& b = positions[skin.indices[t + 1]];
    const Vec3& c = positions[skin.indices[t + 2]];
    const Vec3 e1 = b - a, e2 = c - a;
    const Vec3 pv = cross(d, e2);
    const double det = dot(e1, pv);
    if (std::abs(det) < kParallelDet) continue;
    const double inv = 1.0 / det;
    const Vec3 tv = o - a;
    const double u = dot(tv, pv) * inv;
    if (u < 0.0 || u > 1.0) continue;
    const Vec3 qv = cross(tv, e1);
    const double v = dot(d, qv) * inv;
    if (v < 0.0 || u + v > 1.0) continue;
    const double dist = dot(e2, qv) * inv;
    if (dist >= 0.0 && dist < best_t) {
      best_t = dist;
      best_tri = t;
      best_u = u;
      best_v = v;
    }
  }
  if (rigid.hit() && !(rigid.distance >= best_t)) return rigid;
  if (!std::isfinite(best_t)) return PickHit{};
  // the link with the largest interpolated weight at the hit
  std::vector<double> weight(static_cast<std::size_t>(skin.link_count), 0.0);
  const double bary[3] = {1.0 - best_u - best_v, best_u, best_v};
  for (int corner = 0; corner < 3; ++corner) {
    const std::uint32_t vi = skin.indices[best_tri + static_cast<std::size_t>(corner)];
    for (int k = 0; k < kSkinInfluences; ++k)
      weight[static_cast<std::size_t>(skin.bones[vi][static_cast<std::size_t>(k)])] +=
          bary[corner] * skin.weights[vi][static_cast<std::size_t>(k)];
  }
  PickHit hit;
  for (int l = 0; l < skin.link_count; ++l)
    if (hit.link < 0 ||
        weight[static_cast<std::size_t>(l)] > weight[static_cast<std::size_t>(hit.link)])
      hit.link = l;
  hit.shape = -1;
  hit.distance = best_t;
  hit.p_world = ray_world.at(best_t);
  hit.p_body =
      pose.world_from_body[static_cast<std::size_t>(hit.link)].inverse().apply(hit.p_world);
  return hit;
}

}  // namespace marionette
