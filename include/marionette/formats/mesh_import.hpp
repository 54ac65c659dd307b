// Mesh files (STL, OBJ with its MTL, Collada .dae, glTF 2.0 .gltf/.glb) as one triangle mesh with
// colours, for a URDF's <mesh> visuals. Other extensions are refused: not every assimp reader is
// safe on a bad file (assimp's own invalid/OutOfMemory.off keeps one allocating for a minute).
//
// Every mesh of the file is put in the file's frame through its node transforms (Collada's
// <unit> applied, its <up_axis> ignored, as ROS tools read robot meshes) and joined into one
// list. A vertex's colour is the file's vertex colour, else its material's colour (glTF's linear
// base colour is turned into sRGB), else `fallback`. Lines and points are dropped.
// Errors are one line naming the file: unreadable, no triangles, non-finite coordinates, too many
// triangles.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "marionette/numerics/math.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette {

// Triangles in one file, and in all the meshes of one model, at most (the skin's indices are
// 32-bit; drawing more on a software rasteriser would not keep a frame anyway).
constexpr std::size_t kMaxMeshTriangles = 8'000'000;

struct TriangleMesh {
  std::vector<Vec3> positions;         // the file's frame, the file's units
  std::vector<Vec3> normals;           // unit
  std::vector<Vec3> colors;            // sRGB in [0, 1]
  std::vector<std::uint32_t> indices;  // triangles, counter-clockwise seen from outside

  std::size_t triangle_count() const { return indices.size() / 3; }
};

// Reads a mesh file; vertices without a colour of their own get `fallback`.
Result<TriangleMesh> load_mesh_file(const std::filesystem::path& path, const Vec3& fallback);

}  // namespace marionette
