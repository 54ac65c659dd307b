// Picking on the skinned surface (skin_picking.hpp). Rays meet triangles by Moller-Trumbore.
#include "marionette/view/skin_picking.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace marionette {
namespace {

// |det| below this (metres^2 times the ray's unit length) counts as a ray parallel to a triangle.
constexpr double kParallelDet = 1e-18;

// Whether the ray meets the box (slabs), at a distance of at most `far`.
bool ray_meets_box(const Ray& ray, const Aabb& box, double far) {
  double t0 = 0.0, t1 = far;
  for (int a = 0; a < 3; ++a) {
    const double d = ray.direction[a], o = ray.origin[a];
    if (std::abs(d) < 1e-300) {
      if (o < box.lo[a] || o > box.hi[a]) return false;
      continue;
    }
    double ta = (box.lo[a] - o) / d, tb = (box.hi[a] - o) / d;
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace

void skin_chunk_bounds(const SkinMesh& skin, std::span<const Vec3> positions,
                       std::vector<Aabb>& bounds) {
  const std::size_t triangles = skin.triangle_count();
  bounds.assign((triangles + kSkinPickChunk - 1) / kSkinPickChunk, Aabb{});
  for (std::size_t t = 0; t < triangles; ++t) {
    Aabb& box = bounds[t / kSkinPickChunk];
    for (int c = 0; c < 3; ++c)
      box.add(positions[skin.indices[3 * t + static_cast<std::size_t>(c)]]);
  }
}

PickHit pick_skin(const SkinMesh& skin, const Skeleton& skeleton, std::span<const Vec3> positions,
                  const Pose& pose, const Ray& ray_world) {
  return pick_skin(skin, skeleton, positions, {}, pose, ray_world);
}

PickHit pick_skin(const SkinMesh& skin, const Skeleton& skeleton, std::span<const Vec3> positions,
                  std::span<const Aabb> chunk_bounds, const Pose& pose, const Ray& ray_world) {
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
  const std::size_t chunk_indices = 3 * kSkinPickChunk;
  for (std::size_t t = 0; t + 2 < skin.indices.size(); t += 3) {
    // whole chunks the ray misses (or meets only beyond the best hit) are skipped
    if (!chunk_bounds.empty() && t % chunk_indices == 0 &&
        !ray_meets_box(ray_world, chunk_bounds[t / chunk_indices], best_t)) {
      t += chunk_indices - 3;
      continue;
    }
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
