// Skinned characters: a smooth mesh around a skeleton's links, deformed by linear blend skinning
// (the assignment's eq. 4):
//   p'_i = sum_b w_ib T_b p_i,   T_b = world_from_body_b(pose) * inverse(world_from_body_b(rest)),
// with at most kSkinInfluences bones per vertex, w_ib >= 0, sum_b w_ib = 1. The rest pose is
// q = 0, where world_from_body_b = translate(c_b) (skeleton.hpp), so T_b maps rest-world points.
//
// The mesh is made from the link geometry at rest, so any model with shapes gets one:
//   - the links are split into pieces along the tree: a link continues its parent's piece if it is
//     the child with the largest subtree volume, else it starts a piece of its own (fingers,
//     limbs), so that siblings that touch (fingers) do not grow webs between them;
//   - a piece's surface is the zero set of the smooth union of its shapes' signed distances
//     (polynomial smooth-min, blend radius kBlend x the smaller shape's thickness, joints get
//     fillets instead of creases), polygonised by surface nets on a grid of cell
//     cell_fraction x characteristic_length, each vertex projected onto the zero set by Newton
//     steps; normals are the field's gradient, colours blend the nearby shapes' colours;
//   - shapes thinner than kMinResolvedCells cells (eyes, nails, ears) stay out of the field: the
//     grid would blur them to smudges; so do covers, shapes of another colour lying mostly (60%)
//     inside their link's first shape (hair over the head, a belt), which the field would only
//     smear into a tint while swelling the head over what sits on it (the ears);
//     they are listed in rigid_shapes, to be drawn and picked as the rigid links are, riding on
//     their link;
//   - weights: link b's influence on a vertex at distance d_b outside b's shapes is
//     (1 - smoothstep(0, R_b, d_b))^2, R_b = falloff x b's thickness, over the piece's links, the
//     link its first link hangs from and the first links of the pieces that hang from it; the
//     kSkinInfluences largest are kept and normalised.
// Normals are skinned with the cofactor of the blended 3x3 matrix (proportional to its inverse
// transpose), so they stay perpendicular to the deformed surface.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "marionette/kinematics/pose.hpp"
#include "marionette/numerics/aabb.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette {

constexpr int kSkinInfluences = 4;  // bones per vertex, at most
// Links a skin may have: the shader's bone array (shaders/skin.vert, a 16 KB uniform block).
constexpr int kMaxSkinBones = 256;

struct SkinOptions {
  double cell_fraction = 1.0 / 220.0;  // grid cell / characteristic length
  double blend = 0.5;                  // smooth-union radius / the thinner shape's thickness
  double falloff = 0.6;                // weight falloff distance / the link's thickness
  // Grid points per piece, at most: a finer cell is coarsened to stay within it.
  static constexpr std::int64_t kMaxGridPoints = 6'000'000;
  // Shapes thinner than this many cells are left rigid (SkinMesh::rigid_shapes).
  static constexpr double kMinResolvedCells = 1.5;
  // The coarse level of detail's grid cell / the fine one's (1 or less: none). A software
  // rasteriser pays per triangle: this one has about a third of them, for views where the
  // triangles are small on screen.
  double coarse_factor = 2.6;
};

struct SkinMesh {
  // rest pose (q = 0), world frame
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;                                 // unit
  std::vector<Vec3> colors;                                  // sRGB in [0, 1]
  std::vector<std::array<int, kSkinInfluences>> bones;       // link indices; unused slots 0
  std::vector<std::array<double, kSkinInfluences>> weights;  // >= 0, sum 1; unused slots 0
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside
  std::vector<int> piece_of_link;      // which piece each link's shapes went into
  // (link, shape index) of the shapes too thin for the grid, drawn and picked rigidly
  std::vector<std::array<int, 2>> rigid_shapes;
  int piece_count = 0;
  int link_count = 0;
  double cell = 0.0;  // the finest grid cell used, metres; 0 for a mesh read from a file
  // Per link, the rest-pose box of the vertices it moves (weight > 0); empty for a made skin,
  // whose extent the link shapes give (set_link_bounds fills it for meshes from files).
  std::vector<Aabb> link_bounds;
  // A number no other SkinMesh made in this process has: renderers key their uploads on it.
  std::uint64_t serial = 0;
  // The same surface on a coarser grid (SkinOptions::coarse_factor), with the same pieces, rigid
  // shapes and kind of weights, for drawing from afar; null if not made. Picking uses this mesh.
  std::shared_ptr<const SkinMesh> coarse;

  std::size_t vertex_count() const { return positions.size(); }
  std::size_t triangle_count() const { return indices.size() / 3; }
};

// The skin of a skeleton at rest. Fails (with a message) when no link has shapes or the skeleton
// has more than kMaxSkinBones links.
Result<SkinMesh> make_skin(const Skeleton& skeleton, const SkinOptions& options = {});

// T_b for every link: world_from_body(pose) * inverse(world_from_body(rest)), rigid motions.
void skin_bone_transforms(const Skeleton& skeleton, const Pose& pose, std::vector<Rigid>& bones);

// Eq. 4 on the CPU for vertex v alone: sum_b w_b T_b p_v.
Vec3 skin_position(const SkinMesh& skin, std::span<const Rigid> bones, std::size_t v);

// Eq. 4 on the CPU: the skinned positions (and unit normals, if asked for) for the bone
// transforms of skin_bone_transforms.
void skin_vertices(const SkinMesh& skin, std::span<const Rigid> bones, std::vector<Vec3>& positions,
                   std::vector<Vec3>* normals = nullptr);

// A serial number for a SkinMesh built elsewhere (a mesh read from a file).
std::uint64_t new_skin_serial();

// Fills skin.link_bounds from the vertices and their weights (link_count links).
void set_link_bounds(SkinMesh& skin);

// The posed box of a skin with link_bounds: each link's rest box moved by its bone transform
// (skin_bone_transforms), an empty box when link_bounds is empty.
Aabb posed_skin_bounds(const SkinMesh& skin, std::span<const Rigid> bones);

// Whether shape `shape` of `link` is one of skin.rigid_shapes.
bool is_rigid_shape(const SkinMesh& skin, int link, int shape);

}  // namespace marionette
