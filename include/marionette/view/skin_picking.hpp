// Picking on a skinned character: which link a ray hits first on the deformed skin (skin.hpp).
#pragma once

#include <span>

#include "marionette/motion/skin.hpp"
#include "marionette/view/picking.hpp"

namespace marionette {

// The nearest crossing of `ray_world` with the skinned triangles (`positions` from
// skin_vertices at `pose`): link = the link with the largest weight at the hit (vertex weights
// interpolated barycentrically), p_body = the hit in that link's body frame, shape = -1; or, if
// one of rigid_shapes is hit nearer (pick() against the skeleton's shapes), that hit.
// link = -1 if the ray misses the skin.
PickHit pick_skin(const SkinMesh& skin, const Skeleton& skeleton, std::span<const Vec3> positions,
                  const Pose& pose, const Ray& ray_world);

}  // namespace marionette
