// Skinned characters made elsewhere (Blender, Mixamo, games): glTF 2.0 (.gltf, .glb), FBX, Collada
// (.dae) and DirectX (.x) files read through assimp, as a Model with its own skin and motions.
//
// Skeleton. The bones (the nodes the meshes' vertex weights name) and the nodes between them and
// their lowest common ancestor become joints, parents first (depth first, children in file
// order); the ancestor is the root, a free joint; every other bone a spherical joint; a node
// below a bone that holds no mesh (an end site, "Bone_end") a fixed tip. Names are the node
// names (spaces and '#' made '_', repeats numbered). Links get bone capsules
// (bone_geometry.hpp), which give them mass, are the rigid view, and are picked when the skin is
// hidden.
//
// Rest pose = bind pose. Marionette's rest body frames are world-aligned at each joint centre
// (skeleton.hpp), so with C the file-to-world conversion below and B_j a bone's bind transform
// in the file (P * inverse(offset_j), offset_j the inverse bind matrix, P where the mesh sits: the
// identity, as glTF, Collada and DirectX skin a mesh without its node's transform, or for FBX the
// mesh node's world transform, which assimp's FBX reader folds into the offsets; a non-bone's is
// its parent's times its own node transform):
//   c_j = translation(C B_j),   R_Bj = rotation(C B_j)   (scale taken out)
// and at any animated pose, with W_j the node's world transform from the animated hierarchy,
//   world_from_body_j = [rotation(C W_j) R_Bj^T | translation(C W_j)]
// so T_j = world_from_body_j * inverse(world_from_body_j(rest)) = (C W_j) (C B_j)^-1: the file's
// own skinning matrix, and LBS (skin.hpp) deforms the mesh exactly as the file says. A spherical
// joint's q is log(R_parent^T R_j); the root's translation is its world position minus c_root.
// Marionette's joints rotate only: an animation that moves a non-root joint away from its bind
// offset keeps the bind offset (noted, with the largest difference).
//
// Skin. Each mesh's vertices at rest: p = sum_j w_j (C B_j offset_j) p_mesh = C P p_mesh (normals
// likewise),
// with the file's weights, at most kSkinInfluences per vertex (the largest kept, renormalised; a
// note counts the vertices cut); a bone that is no node of the hierarchy is dropped and its
// weight shared among the vertex's others (noted). A mesh without bones rides on its node's
// nearest joint (else the root) with weight 1. Colours: vertex colours, else the material's base
// or diffuse colour (glTF's linear factors made sRGB); textures are not read (noted). A file
// without any bones loads as one rigid body on a free root (noted).
//
// Motions. Every animation is a clip (keys at every time any channel of a joint has a key, in
// seconds: ticks / ticks-per-second, 25 when the file gives none; looping). The chosen one
// (LoadOptions::animation, by name or index; the first by default) is Model::clip, its name
// Model::clip_name; a note lists them all when there are several.
//
// Coordinates, C = scale * rotation: assimp gives most formats y-up, right-handed; FBX says its
// axes and units in its header (UpAxis, FrontAxis, CoordAxis with signs; UnitScaleFactor,
// centimetres per unit). The file's up becomes +z, its front -y (facing the default camera), its
// right +x (x -> x, y -> z, z -> -y for y-up). Units: glTF is metres; FBX's UnitScaleFactor / 100;
// Collada's <unit> (assimp applies it); DirectX and the others have none, so, as for BVH, the rest
// height h (file units) picks metres (h <= 3), centimetres (h <= 300) or millimetres. A character
// whose lowest point at rest is below the floor (its origin at the pelvis) is lifted onto it
// (noted): C = translate(0, 0, lift) * scale * rotation.
//
// Errors, one line naming the file: what assimp could not read, no meshes, non-finite data, more
// joints than the skin's kMaxSkinBones, too many triangles, an --animation the file lacks.
#pragma once

#include <filesystem>

#include "marionette/formats/load_options.hpp"
#include "marionette/formats/model.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette {

// Whether the file's extension is one load_character_file reads (.gltf .glb .fbx .dae .x, any
// case).
bool is_skinned_character_file(const std::filesystem::path& path);

// Reads a skinned character (see above).
Result<Model> load_character_file(const std::filesystem::path& path,
                                  const LoadOptions& options = {});

}  // namespace marionette
