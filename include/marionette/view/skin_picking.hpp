// Picking on a skinned character: which link a ray hits first on the deformed skin (skin.hpp).
#pragma once

#include <span>
#include <vector>

#include "marionette/motion/skin.hpp"
#include "marionette/numerics/aabb.hpp"
#include "marionette/view/picking.hpp"

namespace marionette {

// The nearest crossing of `ray_world` with the skinned triangles (`positions` from
// skin_vertices at `pose`): link = the link with the largest weight at the hit (vertex weights
// interpolated barycentrically), p_body = the hit in that link's body frame, shape = -1; or, if
// one of rigid_shapes is hit nearer (pick() against the skeleton's shapes), that hit.
// link = -1 if the ray misses the skin.
PickHit pick_skin(const SkinMesh& skin, const Skeleton& skeleton, std::span<const Vec3> positions,
                  const Pose& pose, const Ray& ray_world);

// Triangles per chunk of skin_chunk_bounds: consecutive triangles lie together (the mesh is
// made piece by piece along its grid), so a chunk's box is small.
inline constexpr std::size_t kSkinPickChunk = 64;

// The world box of each run of kSkinPickChunk triangles at `positions`.
void skin_chunk_bounds(const SkinMesh& skin, std::span<const Vec3> positions,
                       std::vector<Aabb>& bounds);

// pick_skin, testing only the triangles of the chunks (skin_chunk_bounds at the same positions)
// whose boxes the ray meets: the same answer, a fraction of the work.
PickHit pick_skin(const SkinMesh& skin, const Skeleton& skeleton, std::span<const Vec3> positions,
                  std::span<const Aabb> chunk_bounds, const Pose& pose, const Ray& ray_world);

}  // namespace marionette
