// The posing session's glTF export (Ctrl+E): the character as drawn and the clip being made.
#include <cstdio>

#include "marionette/formats/gltf_export.hpp"
#include "marionette/session/posing_session.hpp"

namespace marionette {

std::filesystem::path PosingSession::gltf_path() const {
  std::filesystem::path path = clip_path();
  path.replace_extension(".glb");
  return path;
}

Result<void> PosingSession::export_gltf() {
  std::optional<Clip> motion;
  const Clip* clip = &this->clip();
  if (clip->keys.empty()) {
    motion = model_motion_clip(model());
    clip = motion ? &*motion : nullptr;
  }
  GltfExport what;
  what.model = &model();
  what.mesh = skin_visible() ? skin() : nullptr;
  what.clip = clip;
  what.clip_name = clip == &this->clip() ? clip_path().stem().string() : model().clip_name;
  const std::filesystem::path path = gltf_path();
  Result<GltfSummary> written = save_gltf(what, path);
  if (!written) {
    status_.fail("cannot export glTF: " + written.error());
    return make_error(status());
  }
  char line[256];
  std::snprintf(line, sizeof line, "exported %s: %d joints, %zu triangles, %d keys",
                path.string().c_str(), written->joints, written->triangles, written->keys);
  status_.note(line);
  return {};
}

}  // namespace marionette
