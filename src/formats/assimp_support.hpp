// Inside the asset importers (mesh_import.hpp, character_import.hpp): reading a file with assimp
// and turning its types into Marionette's. Every importer goes through read_scene, so every file
// gets the same checks: a size cap, assimp's own validation, and one-line errors naming the file.
#pragma once

#include <assimp/scene.h>
#include <assimp/Importer.hpp>

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include "marionette/formats/mesh_import.hpp"
#include "marionette/numerics/math.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette::assets {

// Files larger than this are refused before assimp reads them.
constexpr std::uintmax_t kMaxAssetFileBytes = 512ull << 20;
// Triangles in one file, at most.
constexpr std::size_t kMaxAssetTriangles = kMaxMeshTriangles;

// An imported scene and the importer that owns it.
struct SceneFile {
  std::unique_ptr<Assimp::Importer> importer;
  const aiScene* scene = nullptr;
  std::string format;  // assimp's "SourceAsset_Format", e.g. "glTF2 Importer"
};

// What read_scene asks assimp for.
struct ReadSettings {
  bool keep_collada_up_axis = true;  // false: ignore <up_axis> (URDF meshes, as ROS tools do)
  bool bones = true;                 // read bones, weights and animations
  // > 0: the file's normals are replaced by smooth ones, shared by faces that meet at less than
  // this angle (degrees); STL files carry only faceted normals
  double smoothing_angle = 0.0;
};

// Reads `path` with assimp (triangulated, identical vertices joined, smooth normals where the file
// has none, data structure validated). Errors: "PATH: cannot read (what assimp says)".
Result<SceneFile> read_scene(const std::filesystem::path& path, const ReadSettings& settings);

// assimp's row-major 4x4 as a column-major Mat4.
Mat4 to_mat4(const aiMatrix4x4& m);

// The colour of a material: its base colour (glTF, PBR) or its diffuse colour, as sRGB in [0, 1];
// false when the material is assimp's default (the file has none) or gives no colour.
bool material_color(const SceneFile& file, unsigned material, Vec3& srgb);

// A vertex colour as sRGB in [0, 1] (glTF's COLOR_0 is linear; the other formats' are taken as
// written).
Vec3 vertex_color(const SceneFile& file, const aiColor4D& c);

// The linear-to-sRGB curve and its inverse for one channel in [0, 1] (glTF's colours are linear).
double srgb_from_linear(double c);
double linear_from_srgb(double c);

// A message from assimp on one line (line breaks become "; ").
std::string one_line(std::string text);

// A file-wide problem: "PATH: what".
inline Error file_error(const std::filesystem::path& path, const std::string& what) {
  return make_error(path.string() + ": " + what);
}

}  // namespace marionette::assets
