// Reading asset files with assimp (assimp_support.hpp).
#include "assimp_support.hpp"

#include <assimp/config.h>
#include <assimp/postprocess.h>

#include <algorithm>
#include <cmath>

namespace marionette::assets {

std::string one_line(std::string text) {
  for (std::size_t at = text.find('\n'); at != std::string::npos; at = text.find('\n', at))
    text.replace(at, 1, "; ");
  std::replace(text.begin(), text.end(), '\r', ' ');
  while (!text.empty() && (text.back() == ' ' || text.back() == ';')) text.pop_back();
  return text;
}

Result<SceneFile> read_scene(const std::filesystem::path& path, const ReadSettings& settings) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    return file_error(path, "is a directory, expected a file");
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) return file_error(path, "cannot open (" + ec.message() + ")");
  if (bytes > kMaxAssetFileBytes)
    return file_error(path, "too large (" + std::to_string(bytes >> 20) + " MB; at most " +
                                std::to_string(kMaxAssetFileBytes >> 20) + " MB)");
  SceneFile file;
  file.importer = std::make_unique<Assimp::Importer>();
  Assimp::Importer& importer = *file.importer;
  importer.SetPropertyBool(AI_CONFIG_IMPORT_COLLADA_IGNORE_UP_DIRECTION,
                           !settings.keep_collada_up_axis);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_CAMERAS, false);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_LIGHTS, false);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_ANIMATIONS, settings.bones);
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_READ_WEIGHTS, settings.bones);
  // FBX's pivots as extra nodes would become extra joints
  importer.SetPropertyBool(AI_CONFIG_IMPORT_FBX_PRESERVE_PIVOTS, false);
  // lines and points are dropped (SortByPType + RemoveComponent's primitive filter)
  importer.SetPropertyInteger(AI_CONFIG_PP_SBP_REMOVE,
                              aiPrimitiveType_POINT | aiPrimitiveType_LINE);
  unsigned flags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                   aiProcess_GenSmoothNormals | aiProcess_SortByPType |
                   aiProcess_ValidateDataStructure;
  if (settings.smoothing_angle > 0.0) {
    importer.SetPropertyInteger(AI_CONFIG_PP_RVC_FLAGS, aiComponent_NORMALS);
    importer.SetPropertyFloat(AI_CONFIG_PP_GSN_MAX_SMOOTHING_ANGLE,
                              static_cast<float>(settings.smoothing_angle));
    flags |= aiProcess_RemoveComponent;
  }
  const aiScene* scene = importer.ReadFile(path.string(), flags);
  if (!scene) {
    std::string why = one_line(importer.GetErrorString());
    if (why.empty()) why = "assimp gave no reason";
    return file_error(path, "cannot read (" + why + ")");
  }
  if (!scene->mRootNode) return file_error(path, "cannot read (the file holds no scene)");
  if (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE)
    return file_error(path, "cannot read (the scene is incomplete: no meshes, or broken data)");
  file.scene = scene;
  if (scene->mMetaData) {
    aiString format;
    if (scene->mMetaData->Get("SourceAsset_Format", format)) file.format = format.C_Str();
  }
  return file;
}

Mat4 to_mat4(const aiMatrix4x4& m) {
  const ai_real* rows = &m.a1;  // a1 a2 a3 a4 b1 ... row by row
  Mat4 out(1.0);
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) out[c][r] = static_cast<double>(rows[4 * r + c]);
  return out;
}

double srgb_from_linear(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

double linear_from_srgb(double c) {
  c = std::clamp(c, 0.0, 1.0);
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

Vec3 vertex_color(const SceneFile& file, const aiColor4D& c) {
  const Vec3 rgb = glm::clamp(Vec3(c.r, c.g, c.b), Vec3(0.0), Vec3(1.0));
  if (!is_finite(rgb)) return Vec3(0.0);
  if (file.format.find("glTF") == std::string::npos) return rgb;
  return {srgb_from_linear(rgb.x), srgb_from_linear(rgb.y), srgb_from_linear(rgb.z)};
}

bool material_color(const SceneFile& file, unsigned material, Vec3& srgb) {
  if (material >= file.scene->mNumMaterials) return false;
  const aiMaterial* m = file.scene->mMaterials[material];
  aiString name;
  if (m->Get(AI_MATKEY_NAME, name) == AI_SUCCESS && name == aiString(AI_DEFAULT_MATERIAL_NAME))
    return false;
  aiColor4D c;
  const bool gltf = file.format.find("glTF") != std::string::npos;
  if (m->Get(AI_MATKEY_BASE_COLOR, c) != AI_SUCCESS &&
      m->Get(AI_MATKEY_COLOR_DIFFUSE, c) != AI_SUCCESS)
    return false;
  const Vec3 rgb(c.r, c.g, c.b);
  if (!is_finite(rgb)) return false;
  // glTF's factors are linear; the other formats' colours are taken as written (sRGB)
  srgb = gltf ? Vec3(srgb_from_linear(rgb.x), srgb_from_linear(rgb.y), srgb_from_linear(rgb.z))
              : glm::clamp(rgb, Vec3(0.0), Vec3(1.0));
  return true;
}

}  // namespace marionette::assets
