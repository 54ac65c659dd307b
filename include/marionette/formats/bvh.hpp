// BVH (Biovision Hierarchy) motion capture: import as a Model carrying a Clip, export a model and
// a clip. The mapping is documented for users in models/README.md ("BVH files").
//
// Import. HIERARCHY becomes a Skeleton in file order (parents before children), MOTION a Clip
// (Model::clip, key i at i * Frame Time, end mode loop). A MOTION section with up to 5 frame
// lines more or fewer than 'Frames:' declares loads with a note (the extra lines, checked like
// frames, are ignored; the missing frames are dropped), as Blender reads such files; a larger
// mismatch, or no frame line at all, is an error. Per BVH joint, by its CHANNELS:
//   any position channel      free (translation, then rotation vector; a position channel the
//                             joint lacks keeps its OFFSET)
//   2 or 3 rotation channels  spherical
//   1 rotation channel        revolute about that file axis (the angle is the joint value)
//   no channels               fixed
//   End Site                  a fixed tip link named PARENT_end (the bone's far end)
// A joint's local rotation is the product of its rotation channels in the order listed,
// R = R_c1(v1) R_c2(v2) R_c3(v3) (degrees), as Blender reads it; position channels give the
// joint's position in its parent's frame (replacing OFFSET, as Blender reads them) and apply
// before the rotation. Rotation vectors are chosen continuous from frame to frame
// (nearest_equivalent_rotation_vector).
//
// Coordinates. Files are y-up (BvhImportOptions::z_up for z-up ones); Marionette is z up:
//   p = scale * M p_file,  M = [x -> x, y -> z, z -> -y] (a +90 degree turn about x)
// so a file's +z (the usual facing direction) becomes -y, towards the default camera, as Blender's
// importer does it. A rotation maps as M R M^T. Scale is metres per file unit; by default it is
// detected from the skeleton's rest height h along the up axis (End Sites included): h <= 3 is
// taken as metres, h <= 300 as centimetres (0.01), more as millimetres (0.001).
//
// Bone geometry: BVH has none; each link gets a capsule to each child and a ball at a tip
// (add_bone_geometry, bone_geometry.hpp).
//
// Export writes the standard layout Blender reads: ROOT with 6 channels (Xposition Yposition
// Zposition Zrotation Xrotation Yrotation), JOINTs with 3 rotation channels (Zrotation Xrotation
// Yrotation), degrees, y-up, End Sites. Per Marionette joint:
//   root (any type)       ROOT, position = the joint's world position, rotation = its rotation
//   revolute, spherical   JOINT with 3 rotation channels (a revolute angle as a rotation about its
//                         axis; it re-imports as spherical with the same rotation)
//   prismatic, free       JOINT with 6 channels (position in the parent frame, then rotation;
//                         re-imports as free)
//   fixed with children   JOINT with 3 rotation channels, always 0 (re-imports as spherical)
//   fixed leaf            End Site at the joint (re-imports as the same fixed tip)
//   other leaves          JOINT, plus an End Site at the far end of the link's geometry
// Importing an export gives every joint the same rotation (within 1e-6 rad; in practice ~1e-13)
// and position; a skeleton read from a BVH with a 6-channel ROOT and 3-rotation-channel JOINTs
// comes back with the same joints and joint values.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>

#include "marionette/formats/model.hpp"
#include "marionette/motion/clip.hpp"
#include "marionette/numerics/math.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette {

struct BvhImportOptions {
  double scale = 0.0;  // metres per file unit; 0 = detect from the rest height (see above)
  bool z_up = false;   // the file is already z-up: no axis change
};

// Parses BVH text into a model whose `clip` holds the motion. `file_name` names the model (its
// stem) and errors: "walk.bvh:12: expected 3 numbers after 'OFFSET', got 'x'".
Result<Model> parse_bvh(std::string_view text, std::string_view file_name,
                        const BvhImportOptions& options = {});

// Reads a .bvh file (see parse_bvh).
Result<Model> load_bvh_file(const std::filesystem::path& path,
                            const BvhImportOptions& options = {});

// The metres per file unit that detection picks for a rest height of `height` file units.
double detect_bvh_scale(double height);

struct BvhExportOptions {
  double units_per_metre = 100.0;  // file units per metre: 100 writes centimetres
  // frames per second; 0 = one frame per key when the keys are evenly spaced (a clip from a BVH
  // round-trips frame for frame), else the clip sampled at 30 fps
  double fps = 0.0;
};

// The BVH text of `clip` played on `skeleton`. Fails if the clip does not fit the skeleton
// (check_clip) or an option is out of range.
Result<std::string> format_bvh(const Skeleton& skeleton, const Clip& clip,
                               const BvhExportOptions& options = {});

// Writes format_bvh's text atomically (temporary file, then rename).
Result<void> save_bvh_file(const Skeleton& skeleton, const Clip& clip,
                           const std::filesystem::path& path, const BvhExportOptions& options = {});

// Euler angles as BVH writes them: axes[i] is 0, 1, 2 for x, y, z (three different axes), and
// R = R_axes[0](angles[0]) R_axes[1](angles[1]) R_axes[2](angles[2]), radians.
Mat3 rotation_from_euler(const std::array<int, 3>& axes, const Vec3& angles);

// The inverse of rotation_from_euler: the middle angle in [-pi/2, pi/2], the others in [-pi, pi];
// at gimbal lock (middle angle +-pi/2) the last angle is 0.
Vec3 euler_from_rotation(const Mat3& rotation, const std::array<int, 3>& axes);

}  // namespace marionette
