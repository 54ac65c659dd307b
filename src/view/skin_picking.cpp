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

// pick_skin's work: `vertex(i)` gives skinned vertex i; chunks whose boxes the ray misses (all
// of them tested when chunk_bounds is empty) are skipped.
template <class VertexAt>
PickHit pick_triangles(const SkinMesh& skin, const Skeleton& skeleton,
                       std::span<const Aabb> chunk_bounds, VertexAt&& vertex, const Pose& pose,
                       const Ray& ray_world) {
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
    const Vec3 a = vertex(skin.indices[t]);
    const Vec3 b = vertex(skin.indices[t + 1]);
    const Vec3 c = vertex(skin.indices[t + 2]);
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

}  // namespace

PickHit pick_skin(const SkinMesh& skin, const Skeleton& skeleton, std::span<const Vec3> positions,
                  const Pose& pose, const Ray& ray_world) {
  return pick_triangles(
      skin, skeleton, {}, [&](std::uint32_t i) { return positions[i]; }, pose, ray_world);
}

SkinPickIndex make_skin_pick_index(const SkinMesh& skin) {
  SkinPickIndex index;
  index.serial = skin.serial;
  const std::size_t triangles = skin.triangle_count();
  const std::size_t chunks = (triangles + kSkinPickChunk - 1) / kSkinPickChunk;
  index.rest_bounds.assign(chunks, Aabb{});
  index.bone_begin.assign(chunks + 1, 0);
  std::vector<char> used(static_cast<std::size_t>(skin.link_count), 0);
  for (std::size_t c = 0; c < chunks; ++c) {
    std::fill(used.begin(), used.end(), 0);
    const std::size_t end = std::min(3 * (c + 1) * kSkinPickChunk, skin.indices.size());
    for (std::size_t i = 3 * c * kSkinPickChunk; i < end; ++i) {
      const std::uint32_t v = skin.indices[i];
      index.rest_bounds[c].add(skin.positions[v]);
      for (int k = 0; k < kSkinInfluences; ++k)
        if (skin.weights[v][static_cast<std::size_t>(k)] > 0.0)
          used[static_cast<std::size_t>(skin.bones[v][static_cast<std::size_t>(k)])] = 1;
    }
    for (int b = 0; b < skin.link_count; ++b)
      if (used[static_cast<std::size_t>(b)]) index.bones.push_back(b);
    index.bone_begin[c + 1] = static_cast<std::uint32_t>(index.bones.size());
  }
  return index;
}

void skin_chunk_bounds(const SkinPickIndex& index, std::span<const Rigid> bones,
                       std::vector<Aabb>& bounds) {
  bounds.assign(index.rest_bounds.size(), Aabb{});
  for (std::size_t c = 0; c < bounds.size(); ++c) {
    const Aabb& rest = index.rest_bounds[c];
    if (rest.empty()) continue;
    for (std::uint32_t k = index.bone_begin[c]; k < index.bone_begin[c + 1]; ++k) {
      const Rigid& t = bones[static_cast<std::size_t>(index.bones[k])];
      for (int corner = 0; corner < 8; ++corner)
        bounds[c].add(
            t.apply(Vec3(corner & 1 ? rest.hi.x : rest.lo.x, corner & 2 ? rest.hi.y : rest.lo.y,
                         corner & 4 ? rest.hi.z : rest.lo.z)));
    }
  }
}

void SkinPickVertices::reset(std::size_t vertex_count) {
  positions.resize(vertex_count);
  if (stamp.size() != vertex_count || generation == std::numeric_limits<std::uint32_t>::max()) {
    stamp.assign(vertex_count, 0);
    generation = 0;
  }
  ++generation;
}

PickHit pick_skin(const SkinMesh& skin, const Skeleton& skeleton, std::span<const Rigid> bones,
                  std::span<const Aabb> chunk_bounds, SkinPickVertices& vertices, const Pose& pose,
                  const Ray& ray_world) {
  auto vertex = [&](std::uint32_t i) {
    if (vertices.stamp[i] != vertices.generation) {
      vertices.positions[i] = skin_position(skin, bones, i);
      vertices.stamp[i] = vertices.generation;
    }
    return vertices.positions[i];
  };
  return pick_triangles(skin, skeleton, chunk_bounds, vertex, pose, ray_world);
}

}  // namespace marionette
