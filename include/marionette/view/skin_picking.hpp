// Picking on a skinned character: which link a ray hits first on the deformed skin (skin.hpp).
#pragma once

#include <cstdint>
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

// Triangles per chunk of a SkinPickIndex: consecutive triangles lie together (the mesh is made
// piece by piece along its grid), so a chunk's box is small.
inline constexpr std::size_t kSkinPickChunk = 64;

// A skin's triangles in chunks of kSkinPickChunk, made once per mesh: each chunk's box at rest
// and the bones that move its vertices (those with a weight above 0).
struct SkinPickIndex {
  std::uint64_t serial = 0;  // the SkinMesh's
  std::vector<Aabb> rest_bounds;
  std::vector<std::uint32_t> bone_begin;  // chunk c's bones: bones[bone_begin[c], bone_begin[c+1])
  std::vector<int> bones;
};

// The chunks of `skin`, their rest boxes and bones.
SkinPickIndex make_skin_pick_index(const SkinMesh& skin);

// A box per chunk holding its skinned triangles for the bone transforms `bones`: a skinned vertex
// is a weighted mean of its T_b p, so it lies in the box of the T_b images of the rest box.
void skin_chunk_bounds(const SkinPickIndex& index, std::span<const Rigid> bones,
                       std::vector<Aabb>& bounds);

// The skinned vertices picks have needed so far at one set of bone transforms: each is skinned
// once, when a chunk the ray meets first uses it; reset() when the bones change.
struct SkinPickVertices {
  std::vector<Vec3> positions;
  std::vector<std::uint32_t> stamp;  // == generation: positions[v] is skinned
  std::uint32_t generation = 0;
  void reset(std::size_t vertex_count);
};

// pick_skin for the bone transforms `bones` (skin_bone_transforms at `pose`) and their chunk boxes
// (skin_chunk_bounds): only the chunks the ray meets are tested and only their vertices skinned.
// The same answer as skinning every vertex, a fraction of the work.
PickHit pick_skin(const SkinMesh& skin, const Skeleton& skeleton, std::span<const Rigid> bones,
                  std::span<const Aabb> chunk_bounds, SkinPickVertices& vertices, const Pose& pose,
                  const Ray& ray_world);

}  // namespace marionette
