// marionette export-bvh: a model and a clip played on it, written as a BVH file.
#include <ostream>

#include "marionette/commandline/cli_values.hpp"
#include "marionette/commandline/command.hpp"
#include "marionette/formats/bvh.hpp"
#include "marionette/formats/clip_file.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/formats/text.hpp"

namespace marionette::cli {
namespace {

int bad(std::ostream& err, const std::string& message) {
  err << "marionette export-bvh: " << message << '\n';
  return kExitBadInput;
}

// --units NAME: file units per metre
Result<double> units_option(const ParsedArgs& args) {
  const std::string text = args.get("units").value_or("cm");
  if (text == "cm") return 100.0;
  if (text == "mm") return 1000.0;
  if (text == "m") return 1.0;
  return make_error("--units: expected cm, mm or m, got " + marionette::quoted(text));
}

// The value after "KEY" on its own line of `text` ("Frames: 12" -> "12"), for the summary line.
std::string header_value(const std::string& text, const std::string& key) {
  const std::size_t at = text.find("\n" + key);
  if (at == std::string::npos) return "?";
  const std::size_t start = at + 1 + key.size();
  return text.substr(start, text.find('\n', start) - start);
}

int run(const ParsedArgs& args, std::ostream& out, std::ostream& err) {
  Result<Model> model = load_model_arg(*args.get("model"), load_options_from(args));
  if (!model) return bad(err, model.error());
  const Skeleton& s = model->skeleton;
  Result<Clip> clip = load_clip_file(*args.get("clip"), &s);
  if (!clip) return bad(err, clip.error());

  BvhExportOptions options;
  const Result<double> units = units_option(args);
  if (!units) return bad(err, units.error());
  options.units_per_metre = *units;
  if (const auto fps = args.get("fps")) {
    Result<double> v = parse_number_arg(*fps, "--fps", "a positive number of frames per second");
    if (!v) return bad(err, v.error());
    if (!(*v > 0.0))
      return bad(err, "--fps: expected a positive number of frames per second, got " +
                          marionette::quoted(*fps));
    options.fps = *v;
  }

  Result<std::string> text = format_bvh(s, *clip, options);
  if (!text) return bad(err, text.error());
  const std::string path = *args.get("out");
  const Result<void> written = write_file_atomic(path, *text);
  if (!written) {
    // a failure to write, not bad input
    err << "marionette export-bvh: " << written.error() << '\n';
    return kExitFailure;
  }
  out << "wrote " << path << ": " << s.joint_count() << " joints, "
      << header_value(*text, "Frames: ") << " frames of " << header_value(*text, "Frame Time: ")
      << " s\n";
  return kExitOk;
}

}  // namespace

Command export_bvh_command() {
  return {
      "export-bvh",
      "write a clip played on a model as a BVH motion-capture file",
      "marionette export-bvh --model FILE --clip CLIP --out FILE.bvh [--fps N] [--units cm|mm|m]",
      "Writes the model's skeleton and the clip's motion as BVH (y-up, degrees; ROOT with 6\n"
      "channels, JOINTs with 3 rotation channels Zrotation Xrotation Yrotation, End Sites), the\n"
      "layout Blender's importer reads. One frame per key when the keys are evenly spaced,\n"
      "else the clip sampled at --fps (default 30). The file is written atomically.",
      with_model_load_options(
          {{"model", "FILE",
            "model file (.model, .urdf, .bvh, .gltf, ...), or a bundled model's name", false, true},
           {"clip", "CLIP", "clip file (.clip) made for this model", false, true},
           {"out", "FILE.bvh", "the BVH file to write", false, true},
           {"fps", "N", "sample the clip at N frames per second instead of one frame per key"},
           {"units", "UNIT", "length unit of the file: cm (default), mm or m"}}),
      run};
}

}  // namespace marionette::cli
