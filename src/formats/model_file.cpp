// The .model loader's entry points, and the skeleton and Model it builds from the joints the line
// parser read (model_file_parser.hpp lists the parser's parts). The format itself is documented
// in models/README.md; model_file_writer.cpp writes it.
#include "marionette/formats/model_file.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "marionette/formats/bvh.hpp"
#include "marionette/formats/character_import.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/formats/urdf_import.hpp"
#include "model_file_parser.hpp"

namespace marionette {
namespace model_format {

Result<Model> Parser::finish() {
  if (joints_.empty()) {
    line_ = std::max(line_, 1);
    fail("no joints (a model needs at least one 'joint NAME TYPE' block)");
    return make_error(error_);
  }
  std::vector<JointDesc> descs;
  descs.reserve(joints_.size());
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    PendingJoint& j = joints_[i];
    if (i > 0 && j.desc.parent < 0) {
      fail_at(j.line, "joint " + in_quotes(j.desc.name) + " has no 'parent' line");
      return make_error(error_);
    }
    if (!j.center_given) {
      fail_at(j.line, "joint " + in_quotes(j.desc.name) + " has no 'center' line");
      return make_error(error_);
    }
    if ((j.desc.type == JointType::kRevolute || j.desc.type == JointType::kPrismatic) &&
        !j.axis_given) {
      fail_at(j.line, "joint " + in_quotes(j.desc.name) + " has no 'axis' line");
      return make_error(error_);
    }
    descs.push_back(j.desc);
  }
  int failed = -1;
  Result<Skeleton> skeleton = Skeleton::create(name_, std::move(descs), density_, &failed);
  if (!skeleton) {
    fail_at(failed >= 0 ? joints_[failed].line : 1, skeleton.error());
    return make_error(error_);
  }
  Model model(std::move(skeleton).value());
  model.damping = damping_;
  model.source = std::string(file_);
  for (const PendingAnimation& a : animation_) {
    SineTerm t = a.term;
    t.dof = model.skeleton.dof_offset(a.joint) + a.term.dof;
    model.animation.push_back(t);
  }
  return model;
}

}  // namespace model_format

Result<Model> parse_model(std::string_view text, std::string_view file_name) {
  return model_format::Parser(text, file_name).run();
}

Result<Model> load_model_file(const std::filesystem::path& path) {
  Result<std::string> text = read_file(path);
  if (!text) return make_error(text.error());
  return parse_model(*text, path.string());
}

Result<Model> load_model(const std::filesystem::path& path, const LoadOptions& options) {
  const std::string ext = path.extension().string();
  if (ext == ".model" || ext.empty()) return load_model_file(path);
  if (ext == ".urdf") return load_urdf_file(path, options);
  // BVH: the skeleton, with the file's MOTION as Model::clip (default import options)
  if (ext == ".bvh" || ext == ".BVH") return load_bvh_file(path);
  // skinned characters through assimp
  if (is_skinned_character_file(path)) return load_character_file(path, options);
  return make_error(path.string() + ": unknown model file type " + model_format::in_quotes(ext) +
                    " (expected .model, .urdf, .bvh, .gltf, .glb, .fbx, .dae or .x)");
}

}  // namespace marionette
