// glTF 2.0 export: a character and a clip for Blender, three.js and game engines.
//
// The document (one scene):
//   nodes     one per joint, parents first, named as the joints; a joint's node has its rest
//             offset from its parent as translation and no rotation (Marionette's rest frames
//             are world-aligned, skeleton.hpp); then one node holding the mesh and the skin.
//   skin      every joint, inverse bind matrices inverse(world_from_body(rest)) (translations),
//             skeleton = the root joint.
//   mesh      the character's mesh given to the exporter (its own from the file, or a skin made
//             for it) and its rigid shapes (all of them when no mesh is given), one primitive:
//             POSITION, NORMAL, COLOR_0 (linear), JOINTS_0 / WEIGHTS_0 (a rigid shape's vertices
//             on their link with weight 1), indices.
//   animation the clip, if one is given: at the clip's key times (shifted to start at 0 if the
//             first is negative), LINEAR, one rotation channel per revolute, spherical and free
//             joint (the joint's rotation relative to rest as a unit quaternion), one translation
//             channel per free and prismatic joint (rest offset plus the joint's translation).
//             Where a joint turns more than kMaxTurnPerKey between keys, keys sampled from the
//             clip (sample_clip) are added between them, so glTF's slerp follows the clip.
// Coordinates: glTF is y-up, Marionette z-up: p_gltf = (x, z, -y), a -90 degree turn about x
// (the inverse of the importers'), and rotations R_gltf = G R G^T. Metres both.
// A joint's world transform in the file at a key is so world_from_body(q_key) turned by G: the
// node world positions a glTF reader computes are Marionette's FK positions.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "marionette/formats/model.hpp"
#include "marionette/motion/clip.hpp"
#include "marionette/motion/skin.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette {

// Largest rotation of one joint between two exported keys, radians (more gets keys between).
constexpr double kMaxTurnPerKey = 1.0;

struct GltfExport {
  const Model* model = nullptr;
  const SkinMesh* mesh = nullptr;  // drawn with the model's rigid shapes it does not cover
  const Clip* clip = nullptr;      // must pass check_clip for the model; null: no animation
  std::string clip_name;           // the animation's name ("" -> "clip")
};

// What an export wrote, for the command's summary line.
struct GltfSummary {
  int joints = 0;
  std::size_t vertices = 0, triangles = 0;
  int keys = 0;             // animation keys (0: no animation)
  double time_shift = 0.0;  // seconds added to every key time
};

// The file's bytes: a .glb container, or .gltf JSON with its buffer inside as a data: URI.
Result<std::string> format_gltf(const GltfExport& what, bool binary,
                                GltfSummary* summary = nullptr);

// Writes `path` (.glb binary, anything else .gltf JSON) atomically (file_io.hpp).
Result<GltfSummary> save_gltf(const GltfExport& what, const std::filesystem::path& path);

// Frames per second at which a model's sine animation is sampled into a clip.
constexpr double kSineClipFps = 30.0;

// The model's own motion as a clip, for an export without one: its Model::clip, else its sine
// animation over the longest term's period at kSineClipFps (looping), else none.
std::optional<Clip> model_motion_clip(const Model& model);

}  // namespace marionette
