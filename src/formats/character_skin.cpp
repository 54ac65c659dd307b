// The skin of an imported character (character_import.hpp): every mesh's vertices at rest,
//   p = sum_j w_j K_j p_mesh,   K_j = C B_j offset_j   (normals by the blended matrix's cofactor),
// B_j = P offset_j^-1 with P where the mesh sits (mesh_placement), so K_j = C P for every bone of
// a consistent file;
// with the file's weights cut to kSkinInfluences per vertex and renormalised; a mesh without
// bones rides rigidly on its node's nearest joint. Colours are vertex colours, else the
// material's.
#include <algorithm>
#include <functional>
#include <glm/matrix.hpp>
#include <string>

#include "character_parts.hpp"
#include "marionette/formats/text.hpp"

namespace marionette::character {
namespace {

// A vertex colour when the file has neither vertex nor material colours (a light grey).
const Vec3 kDefaultSkinColor{0.75, 0.75, 0.75};

struct Influence {
  int joint = 0;
  double weight = 0.0;
  int matrix = 0;  // index into the mesh's K matrices
};

struct Counts {
  std::size_t cut = 0;         // vertices with more than kSkinInfluences influences
  std::size_t unweighted = 0;  // vertices of a skinned mesh without weights
  bool textured = false;
};

// Appends one mesh (placed by the node that holds it) to the skin.
Result<void> append_mesh(Character& c, const aiNode* node, const aiMesh* mesh, SkinMesh& skin,
                         Counts& counts) {
  // the matrices K: one per bone that is a joint, and the rigid one of the mesh's node
  std::vector<Mat4> k;
  std::vector<int> joint_of_matrix;
  const int node_joint = std::max(nearest_joint(c, node), 0);
  {
    const JointNode& j = c.joints[static_cast<std::size_t>(node_joint)];
    // the node's place relative to its joint in the default pose, carried to the joint's bind
    const Mat4 relative = glm::inverse(node_world(j.node)) * node_world(node);
    // a skinned mesh's unweighted vertices stay where the mesh sits at the bind pose
    const bool above = nearest_joint(c, node) < 0 || mesh->mNumBones > 0;
    k.push_back(c.conversion * (above ? mesh_placement(c, node, mesh) : j.bind_file * relative));
    joint_of_matrix.push_back(node_joint);
  }
  std::vector<std::vector<Influence>> influences(mesh->mNumVertices);
  for (unsigned b = 0; b < mesh->mNumBones; ++b) {
    const aiBone* bone = mesh->mBones[b];
    const aiNode* bone_node = c.file.scene->mRootNode->FindNode(bone->mName);
    const auto it = bone_node ? c.joint_of.find(bone_node) : c.joint_of.end();
    if (it == c.joint_of.end()) continue;  // noted with the joints
    const JointNode& j = c.joints[static_cast<std::size_t>(it->second)];
    const int matrix = static_cast<int>(k.size());
    k.push_back(c.conversion * j.bind_file * assets::to_mat4(bone->mOffsetMatrix));
    joint_of_matrix.push_back(it->second);
    for (unsigned w = 0; w < bone->mNumWeights; ++w) {
      const aiVertexWeight& vw = bone->mWeights[w];
      if (vw.mVertexId >= mesh->mNumVertices)
        return c.error("bone " + marionette::quoted(bone->mName.C_Str()) + " weighs vertex " +
                       std::to_string(vw.mVertexId) + ", past the mesh's " +
                       std::to_string(mesh->mNumVertices) + " vertices");
      if (!std::isfinite(vw.mWeight)) return c.error("a bone weight is not finite");
      if (vw.mWeight > 0.0f)
        influences[vw.mVertexId].push_back({it->second, static_cast<double>(vw.mWeight), matrix});
    }
  }
  for (const Mat4& m : k)
    for (int col = 0; col < 4; ++col)
      if (!is_finite(Vec3(m[col])) || !std::isfinite(m[col][3]))
        return c.error("a bind matrix of mesh " + marionette::quoted(mesh->mName.C_Str()) +
                       " is not finite");

  Vec3 material = kDefaultSkinColor;
  assets::material_color(c.file, mesh->mMaterialIndex, material);
  if (mesh->mMaterialIndex < c.file.scene->mNumMaterials) {
    const aiMaterial* m = c.file.scene->mMaterials[mesh->mMaterialIndex];
    if (m->GetTextureCount(aiTextureType_DIFFUSE) > 0 ||
        m->GetTextureCount(aiTextureType_BASE_COLOR) > 0)
      counts.textured = true;
  }
  const std::uint32_t base = static_cast<std::uint32_t>(skin.positions.size());
  const bool skinned = mesh->mNumBones > 0;
  for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
    std::vector<Influence>& inf = influences[v];
    // the largest influences, one per joint, renormalised
    std::sort(inf.begin(), inf.end(),
              [](const Influence& a, const Influence& b) { return a.weight > b.weight; });
    if (inf.size() > static_cast<std::size_t>(kSkinInfluences)) {
      ++counts.cut;
      inf.resize(kSkinInfluences);
    }
    double total = 0.0;
    for (const Influence& i : inf) total += i.weight;
    if (!(total > 0.0)) {
      if (skinned) ++counts.unweighted;
      inf.assign(1, {node_joint, 1.0, 0});
      total = 1.0;
    }
    // the rest position and normal: the blend of the K matrices
    Mat4 blend(0.0);
    std::array<int, kSkinInfluences> bones{};
    std::array<double, kSkinInfluences> weights{};
    for (std::size_t i = 0; i < inf.size(); ++i) {
      const double w = inf[i].weight / total;
      blend += w * k[static_cast<std::size_t>(inf[i].matrix)];
      bones[i] = inf[i].joint;
      weights[i] = w;
    }
    const aiVector3D& p = mesh->mVertices[v];
    const Vec3 position(blend * glm::dvec4(p.x, p.y, p.z, 1.0));
    if (!is_finite(position))
      return c.error("a vertex of mesh " + marionette::quoted(mesh->mName.C_Str()) +
                     " is not finite");
    skin.positions.push_back(position);
    Vec3 n(0, 0, 1);
    if (mesh->mNormals) {
      const Mat3 r(blend);
      const Mat3 cofactor(cross(r[1], r[2]), cross(r[2], r[0]), cross(r[0], r[1]));
      const aiVector3D& a = mesh->mNormals[v];
      const Vec3 m = cofactor * Vec3(a.x, a.y, a.z);
      if (norm(m) > 0.0 && is_finite(m)) n = m / norm(m);
    }
    skin.normals.push_back(n);
    if (mesh->mColors[0]) {
      skin.colors.push_back(assets::vertex_color(c.file, mesh->mColors[0][v]));
    } else {
      skin.colors.push_back(material);
    }
    skin.bones.push_back(bones);
    skin.weights.push_back(weights);
  }
  // a mirroring placement turns the winding around
  const bool flip = glm::determinant(Mat3(k.size() > 1 ? k[1] : k[0])) < 0.0;
  for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
    const aiFace& face = mesh->mFaces[f];
    if (face.mNumIndices != 3) continue;
    skin.indices.push_back(base + face.mIndices[0]);
    skin.indices.push_back(base + face.mIndices[flip ? 2 : 1]);
    skin.indices.push_back(base + face.mIndices[flip ? 1 : 2]);
  }
  return {};
}

}  // namespace

Result<SkinMesh> build_skin(Character& c, int link_count) {
  SkinMesh skin;
  skin.link_count = link_count;
  Counts counts;
  std::size_t triangles = 0;
  Result<void> status;
  const std::function<void(const aiNode*)> visit = [&](const aiNode* node) {
    for (unsigned m = 0; m < node->mNumMeshes && status; ++m) {
      const aiMesh* mesh = c.file.scene->mMeshes[node->mMeshes[m]];
      if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
      triangles += mesh->mNumFaces;
      if (triangles > kMaxMeshTriangles) {
        status =
            c.error("too many triangles (more than " + std::to_string(kMaxMeshTriangles) + ")");
        return;
      }
      status = append_mesh(c, node, mesh, skin, counts);
    }
    for (unsigned i = 0; i < node->mNumChildren && status; ++i) visit(node->mChildren[i]);
  };
  visit(c.file.scene->mRootNode);
  if (!status) return make_error(status.error());
  if (skin.indices.empty()) return c.error("holds no triangles");
  const std::string file = c.path.string();
  if (counts.cut > 0)
    c.notes.push_back(file + ": " + std::to_string(counts.cut) + " vertices had more than " +
                      std::to_string(kSkinInfluences) +
                      " bone influences: the largest kept, renormalised");
  if (counts.unweighted > 0)
    c.notes.push_back(file + ": " + std::to_string(counts.unweighted) +
                      " vertices of skinned meshes have no weights: they ride on their mesh's "
                      "joint");
  if (counts.textured)
    c.notes.push_back(file + ": textures are not drawn (the materials' base colours are)");
  set_link_bounds(skin);
  skin.serial = new_skin_serial();
  return skin;
}

}  // namespace marionette::character
