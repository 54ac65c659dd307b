// marionette export-gltf: a model, its mesh and a clip as a glTF 2.0 file (gltf_export.hpp).
#include <cstdio>
#include <ostream>

#include "marionette/commandline/cli_values.hpp"
#include "marionette/commandline/command.hpp"
#include "marionette/formats/clip_file.hpp"
#include "marionette/formats/gltf_export.hpp"
#include "marionette/formats/text.hpp"

namespace marionette::cli {
namespace {

int bad(std::ostream& err, const std::string& message) {
  err << "marionette export-gltf: " << message << '\n';
  return kExitBadInput;
}

int run(const ParsedArgs& args, std::ostream& out, std::ostream& err) {
  Result<Model> model = load_model_arg(*args.get("model"), load_options_from(args));
  if (!model) return bad(err, model.error());
  print_notes(*model, err, "export-gltf");
  const std::string path = *args.get("out");
  std::string ext = std::filesystem::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (ext != ".glb" && ext != ".gltf")
    return bad(err, "--out: expected a .glb or .gltf file name, got " + marionette::quoted(path));

  // the clip: --clip, else the model's own motion
  std::optional<Clip> clip;
  std::string clip_name = model->clip_name;
  if (const auto file = args.get("clip")) {
    Result<Clip> loaded = load_clip_file(*file, &model->skeleton);
    if (!loaded) return bad(err, loaded.error());
    clip = std::move(loaded).value();
    clip_name = std::filesystem::path(*file).stem().string();
  } else {
    clip = model_motion_clip(*model);
  }
  GltfExport what;
  what.model = &*model;
  what.mesh = model->mesh.get();
  what.clip = clip ? &*clip : nullptr;
  what.clip_name = clip_name;
  Result<GltfSummary> written = save_gltf(what, path);
  if (!written) return bad(err, written.error());
  char line[256];
  std::snprintf(line, sizeof line, "wrote %s: %d joints, %zu vertices, %zu triangles, ",
                path.c_str(), written->joints, written->vertices, written->triangles);
  out << line;
  if (written->keys > 0)
    out << written->keys << " animation keys"
        << (written->time_shift > 0.0 ? " (shifted to start at 0)" : "") << '\n';
  else
    out << "no animation\n";
  return kExitOk;
}

}  // namespace

Command export_gltf_command() {
  return {
      "export-gltf",
      "write a model, its mesh and a clip as glTF 2.0 (.glb or .gltf) for Blender, three.js, "
      "engines",
      "marionette export-gltf --model FILE [--clip CLIP] --out FILE.glb|FILE.gltf",
      "Writes the skeleton as nodes with a skin, the model's mesh (an imported character's skin,\n"
      "a URDF's meshes) and its shapes as one skinned mesh, and the clip (--clip, else the\n"
      "model's own motion) as an animation: one rotation channel per joint, translation for\n"
      "free and prismatic joints. y-up, metres. .glb is binary; .gltf holds its buffer as a\n"
      "data: URI. The file is written atomically.",
      with_model_load_options(
          {{"model", "FILE",
            "model file (.model, .urdf, .bvh, .gltf, ...), or a bundled model's name", false, true},
           {"clip", "CLIP",
            "clip file (.clip) made for this model (default: the model's own motion)"},
           {"out", "FILE", "the .glb or .gltf file to write", false, true}}),
      run};
}

}  // namespace marionette::cli
