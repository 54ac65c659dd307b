// Mesh files through assimp, joined into one triangle mesh in the file's frame (mesh_import.hpp).
#include "marionette/formats/mesh_import.hpp"

#include <cctype>
#include <glm/matrix.hpp>
#include <string>

#include "assimp_support.hpp"

namespace marionette {
namespace {

// STL facets that meet at less than this share smooth normals (degrees; a CAD part's fillets are
// smooth, its edges stay sharp).
constexpr double kStlSmoothingDegrees = 35.0;

// Below this |det| a node transform is taken as degenerate (a zero scale): its meshes are skipped.
constexpr double kMinTransformDeterminant = 1e-30;

// Appends the triangles of node `node` and its children, placed by `parent` * their transforms.
void append_node(const assets::SceneFile& file, const aiNode* node, const Mat4& parent,
                 const Vec3& fallback, TriangleMesh& out, std::size_t& triangles) {
  const Mat4 world = parent * assets::to_mat4(node->mTransformation);
  const Mat3 linear(world);
  const double det = glm::determinant(linear);
  const Mat3 normal_matrix =
      std::abs(det) > kMinTransformDeterminant ? glm::transpose(glm::inverse(linear)) : Mat3(1.0);
  for (unsigned k = 0; k < node->mNumMeshes && std::abs(det) > kMinTransformDeterminant; ++k) {
    const aiMesh* mesh = file.scene->mMeshes[node->mMeshes[k]];
    if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
    Vec3 material = fallback;
    assets::material_color(file, mesh->mMaterialIndex, material);
    const std::uint32_t base = static_cast<std::uint32_t>(out.positions.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      out.positions.push_back(Vec3(world * glm::dvec4(p.x, p.y, p.z, 1.0)));
      Vec3 n(0.0, 0.0, 1.0);
      if (mesh->mNormals) {
        const aiVector3D& a = mesh->mNormals[v];
        const Vec3 m = normal_matrix * Vec3(a.x, a.y, a.z);
        if (norm(m) > 0.0 && is_finite(m)) n = m / norm(m);
      }
      out.normals.push_back(n);
      if (mesh->mColors[0]) {
        out.colors.push_back(assets::vertex_color(file, mesh->mColors[0][v]));
      } else {
        out.colors.push_back(material);
      }
    }
    // a mirroring transform turns the winding around
    const bool flip = det < 0.0;
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3) continue;
      out.indices.push_back(base + face.mIndices[0]);
      out.indices.push_back(base + face.mIndices[flip ? 2 : 1]);
      out.indices.push_back(base + face.mIndices[flip ? 1 : 2]);
      ++triangles;
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c)
    append_node(file, node->mChildren[c], world, fallback, out, triangles);
}

}  // namespace

Result<TriangleMesh> load_mesh_file(const std::filesystem::path& path, const Vec3& fallback) {
  std::string ext = path.extension().string();
  for (char& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  // assimp's other readers are not all safe on bad files (one allocates for a minute)
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return assets::file_error(path, "is a directory, expected a file");
  if (ext != ".stl" && ext != ".obj" && ext != ".dae" && ext != ".gltf" && ext != ".glb")
    return assets::file_error(
        path, "unsupported mesh format '" + ext + "' (expected .stl, .obj, .dae, .gltf or .glb)");
  assets::ReadSettings settings;
  settings.keep_collada_up_axis = false;
  settings.bones = false;
  // STL holds one normal per facet: shade smoothly across edges gentler than this
  if (ext == ".stl") settings.smoothing_angle = kStlSmoothingDegrees;
  Result<assets::SceneFile> file = assets::read_scene(path, settings);
  if (!file) return make_error(file.error());
  // the triangle count first, so a huge file is refused before anything is copied
  std::size_t total = 0;
  for (unsigned m = 0; m < file->scene->mNumMeshes; ++m)
    total += file->scene->mMeshes[m]->mNumFaces;
  if (total > assets::kMaxAssetTriangles)
    return assets::file_error(path, "too many triangles (" + std::to_string(total) + "; at most " +
                                        std::to_string(assets::kMaxAssetTriangles) + ")");
  TriangleMesh mesh;
  std::size_t triangles = 0;
  append_node(*file, file->scene->mRootNode, Mat4(1.0), fallback, mesh, triangles);
  if (triangles == 0) return assets::file_error(path, "holds no triangles");
  // nodes that share a mesh draw it once each
  if (triangles > assets::kMaxAssetTriangles)
    return assets::file_error(
        path, "too many triangles once its nodes are placed (" + std::to_string(triangles) + ")");
  for (const Vec3& p : mesh.positions)
    if (!is_finite(p)) return assets::file_error(path, "has a vertex that is not finite");
  return mesh;
}

}  // namespace marionette
