// A URDF's <mesh> visuals: read (each file once per colour), boxed (a link drawn only with meshes
// gets a box around them in its link frame instead of its stand-in capsules), and joined into the
// model's mesh: every vertex placed where its visual sits at rest (world_from_visual * scale),
// riding on its link with weight 1, so the skin pass draws the meshes rigidly and picking on the
// skin names the link. A file that cannot be found or read leaves its link's capsules drawn,
// with one note naming it.
#include <algorithm>
#include <array>
#include <map>
#include <memory>
#include <string>
#include <utility>

#include "marionette/formats/mesh_paths.hpp"
#include "urdf_parser.hpp"

namespace marionette::urdf {
namespace {

// A fitted box is at least this thick on each side (a flat mesh, a plate), metres.
constexpr double kMinBoxSize = 1e-3;

// The rest-pose world positions of a visual's vertices.
template <class F>
void for_each_placed(const BakedJoints::MeshVisual& v, const TriangleMesh& mesh, F&& f) {
  for (const Vec3& p : mesh.positions) f(v.world_from_visual.apply(v.scale * p));
}

// Appends `mesh`, scaled and placed, to `skin` on `link`.
void append_rigid(SkinMesh& skin, const TriangleMesh& mesh, const BakedJoints::MeshVisual& v) {
  const std::uint32_t base = static_cast<std::uint32_t>(skin.positions.size());
  const Vec3 inverse_scale = 1.0 / v.scale;
  for_each_placed(v, mesh, [&](const Vec3& p) { skin.positions.push_back(p); });
  for (std::size_t k = 0; k < mesh.positions.size(); ++k) {
    // normals take the inverse scale (the inverse transpose of a diagonal matrix)
    const Vec3 n = v.world_from_visual.rotation * (inverse_scale * mesh.normals[k]);
    const double length = norm(n);
    skin.normals.push_back(length > 0.0 ? n / length : Vec3(0, 0, 1));
    skin.colors.push_back(mesh.colors[k]);
    skin.bones.push_back({v.link, 0, 0, 0});
    skin.weights.push_back({1.0, 0.0, 0.0, 0.0});
  }
  // a mirroring scale turns the winding around
  const bool flip = v.scale.x * v.scale.y * v.scale.z < 0.0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    skin.indices.push_back(base + mesh.indices[t]);
    skin.indices.push_back(base + mesh.indices[t + (flip ? 2 : 1)]);
    skin.indices.push_back(base + mesh.indices[t + (flip ? 1 : 2)]);
  }
}

}  // namespace

LoadedMeshes load_meshes(const BakedJoints& baked, std::string_view urdf_file,
                         const LoadOptions& options) {
  LoadedMeshes out;
  out.mesh.resize(baked.meshes.size());
  out.drawn.assign(baked.descs.size(), 0);
  const std::string file(urdf_file);
  if (baked.descs.size() > static_cast<std::size_t>(kMaxSkinBones)) {
    if (!baked.meshes.empty())
      out.notes.push_back(file + ": meshes not drawn: " + std::to_string(baked.descs.size()) +
                          " links, at most " + std::to_string(kMaxSkinBones) +
                          " can carry meshes; links drawn only with meshes are capsules");
    return out;
  }
  std::map<std::pair<std::string, std::array<double, 3>>,
           std::pair<std::shared_ptr<const TriangleMesh>, std::string>>
      cache;
  std::size_t triangles = 0;
  for (std::size_t k = 0; k < baked.meshes.size(); ++k) {
    const BakedJoints::MeshVisual& v = baked.meshes[k];
    const std::string& link = baked.descs[static_cast<std::size_t>(v.link)].link.name;
    const std::string where =
        file + ":" + std::to_string(v.line) + ": mesh " + in_quotes(v.file) + " not drawn: ";
    const std::string fallback =
        "; link " + in_quotes(link) +
        (baked.mesh_only[static_cast<std::size_t>(v.link)] ? " is drawn as capsules"
                                                           : " is drawn without it");
    Result<std::filesystem::path> path = resolve_mesh_path(v.file, file, options.package_paths);
    if (!path) {
      out.notes.push_back(where + path.error() + fallback);
      continue;
    }
    if (!(v.scale.x != 0.0 && v.scale.y != 0.0 && v.scale.z != 0.0)) {
      out.notes.push_back(where + "<mesh scale> has a zero component" + fallback);
      continue;
    }
    const auto key = std::make_pair(path->string(), std::array{v.color.x, v.color.y, v.color.z});
    auto it = cache.find(key);
    if (it == cache.end()) {
      Result<TriangleMesh> read = load_mesh_file(*path, v.color);
      it = cache
               .emplace(key, read ? std::make_pair(std::make_shared<const TriangleMesh>(
                                                       std::move(read).value()),
                                                   std::string())
                                  : std::make_pair(nullptr, read.error()))
               .first;
    }
    const auto& [mesh, error] = it->second;
    if (!mesh) {
      out.notes.push_back(where + error + fallback);
      continue;
    }
    if (triangles + mesh->triangle_count() > kMaxMeshTriangles) {
      out.notes.push_back(where + "the robot's meshes pass " + std::to_string(kMaxMeshTriangles) +
                          " triangles" + fallback);
      continue;
    }
    triangles += mesh->triangle_count();
    out.mesh[k] = mesh;
    out.drawn[static_cast<std::size_t>(v.link)] = 1;
  }
  return out;
}

void fit_mesh_boxes(BakedJoints& baked, const LoadedMeshes& loaded) {
  const std::size_t n = baked.descs.size();
  std::vector<Vec3> lo(n, Vec3(INFINITY)), hi(n, Vec3(-INFINITY));
  std::vector<Vec3> color(n, kDefaultShapeColor);  // the colour of the link's largest mesh
  std::vector<std::size_t> largest(n, 0);
  for (std::size_t k = 0; k < baked.meshes.size(); ++k) {
    const BakedJoints::MeshVisual& v = baked.meshes[k];
    const std::size_t l = static_cast<std::size_t>(v.link);
    if (!loaded.mesh[k] || !baked.mesh_only[l]) continue;
    if (loaded.mesh[k]->positions.size() > largest[l]) {
      largest[l] = loaded.mesh[k]->positions.size();
      color[l] = v.color;
    }
    // the vertices in the URDF link frame: R_link^T (p_world - c)
    const Mat3 link_from_world = glm::transpose(baked.world_from_link[l]);
    const Vec3 c = baked.descs[l].center;
    for_each_placed(v, *loaded.mesh[k], [&](const Vec3& p) {
      const Vec3 q = link_from_world * (p - c);
      lo[l] = glm::min(lo[l], q);
      hi[l] = glm::max(hi[l], q);
    });
  }
  for (std::size_t l = 0; l < n; ++l) {
    if (!(lo[l].x <= hi[l].x)) continue;
    Shape box;
    box.type = ShapeType::kBox;
    box.center = baked.world_from_link[l] * (0.5 * (lo[l] + hi[l]));
    box.size = glm::max(hi[l] - lo[l], Vec3(kMinBoxSize));
    box.rpy = rpy_from_rotation(baked.world_from_link[l]);
    box.color = color[l];
    baked.descs[l].link.shapes = {box};
  }
}

void attach_meshes(Model& model, const BakedJoints& baked, const LoadedMeshes& loaded) {
  for (const std::string& note : loaded.notes) model.notes.push_back(note);
  auto skin = std::make_shared<SkinMesh>();
  const Skeleton& s = model.skeleton;
  skin->link_count = s.link_count();
  for (std::size_t k = 0; k < baked.meshes.size(); ++k)
    if (loaded.mesh[k]) append_rigid(*skin, *loaded.mesh[k], baked.meshes[k]);
  if (skin->indices.empty()) return;
  // the primitives stay drawn beside the meshes, and the capsules of links whose meshes failed;
  // the boxes that stand in for meshes are not drawn over them
  for (int l = 0; l < s.link_count(); ++l) {
    if (baked.mesh_only[static_cast<std::size_t>(l)] && loaded.drawn[static_cast<std::size_t>(l)])
      continue;
    for (int k = 0; k < static_cast<int>(s.link(l).shapes.size()); ++k)
      skin->rigid_shapes.push_back({l, k});
  }
  set_link_bounds(*skin);
  skin->serial = new_skin_serial();
  model.mesh = std::move(skin);
}

}  // namespace marionette::urdf
