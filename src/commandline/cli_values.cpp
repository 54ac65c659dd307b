#include "marionette/commandline/cli_values.hpp"

#include <unistd.h>

#include <ostream>

#include "marionette/formats/link_frames.hpp"
#include "marionette/formats/model_file.hpp"
#include "marionette/formats/text.hpp"

#ifndef MARIONETTE_MODELS_DIR
#define MARIONETTE_MODELS_DIR "models"
#endif

namespace marionette::cli {

std::filesystem::path bundled_models_dir() {
  // next to the executable's build tree first (an installed or moved copy), then the source tree
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (const auto& candidate :
         {exe.parent_path() / "models", exe.parent_path().parent_path() / "models"})
      if (std::filesystem::is_directory(candidate, ec)) return candidate;
  }
  return MARIONETTE_MODELS_DIR;
}

Result<Model> load_model_arg(const std::string& value, const LoadOptions& options) {
  std::filesystem::path path(value);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec) && !path.has_parent_path() && !path.has_extension()) {
    for (const char* ext : {".model", ".urdf", ".bvh"}) {
      const std::filesystem::path bundled = bundled_models_dir() / (value + ext);
      if (std::filesystem::exists(bundled, ec)) {
        path = bundled;
        break;
      }
    }
  }
  return load_model(path, options);
}

std::vector<OptionSpec> model_load_options() {
  return {{"package-path", "DIR",
           "where URDF packages are (package://NAME/...), searched before ROS_PACKAGE_PATH", true},
          {"animation", "NAME|INDEX",
           "the animation of an imported character to play (default: its first)"}};
}

std::vector<OptionSpec> with_model_load_options(std::vector<OptionSpec> specs) {
  for (OptionSpec& o : model_load_options()) specs.push_back(std::move(o));
  return specs;
}

LoadOptions load_options_from(const ParsedArgs& args) {
  LoadOptions options;
  for (const std::string& dir : args.all("package-path")) options.package_paths.emplace_back(dir);
  options.animation = args.get("animation").value_or("");
  return options;
}

void print_notes(const Model& model, std::ostream& err, std::string_view command) {
  for (const std::string& note : model.notes)
    err << "marionette " << command << ": note: " << note << '\n';
}

Result<double> parse_number_arg(std::string_view text, std::string_view option,
                                std::string_view what, bool angle) {
  const auto v = angle ? parse_angle(text) : parse_number(text);
  if (v && within_file_range(*v)) return *v;
  return make_error(std::string(option) + ": expected " + std::string(what) + ", got " +
                    marionette::quoted(text) +
                    (v ? " (numbers are " + std::string(kFileNumberRange) + ")" : ""));
}

Result<std::vector<double>> parse_number_list_arg(std::string_view text, std::string_view option,
                                                  std::string_view what, bool angle) {
  std::vector<double> out;
  if (text.empty()) return out;
  for (;;) {
    const std::size_t cut = text.find(',');
    Result<double> v = parse_number_arg(text.substr(0, cut), option, what, angle);
    if (!v) return make_error(v.error());
    out.push_back(*v);
    if (cut == std::string_view::npos) return out;
    text.remove_prefix(cut + 1);
  }
}

Result<std::vector<double>> parse_exact_list(std::string_view text, std::size_t count,
                                             std::string_view option, std::string_view what) {
  const auto parsed = parse_number_list(text, ',', /*angles=*/false);
  if (!parsed)
    return make_error(std::string(option) + ": expected comma-separated numbers, got " +
                      marionette::quoted(text));
  Result<std::vector<double>> values = parse_number_list_arg(text, option, "a number");
  if (!values) return make_error(values.error());
  if (values->size() != count)
    return make_error(std::string(option) + ": expected " + std::to_string(count) + " numbers (" +
                      std::string(what) + "), got " + std::to_string(values->size()));
  return *values;
}

Result<Pin> parse_pin(std::string_view text, const Model& model) {
  const Skeleton& skeleton = model.skeleton;
  const std::string shown(text);
  const std::size_t colon = text.rfind(':');
  const std::size_t eq = text.find('=', colon == std::string_view::npos ? 0 : colon);
  if (colon == std::string_view::npos || eq == std::string_view::npos || colon == 0)
    return make_error("--pin: expected LINK:lx,ly,lz=wx,wy,wz, got " + marionette::quoted(shown));
  const std::string link(text.substr(0, colon));
  Pin pin;
  pin.link = skeleton.find_link(link);
  if (pin.link < 0) {
    std::string names;
    for (int i = 0; i < skeleton.link_count() && i < 12; ++i)
      names += (i ? ", " : "") + skeleton.link(i).name;
    if (skeleton.link_count() > 12) names += ", ...";
    return make_error("--pin: unknown link " + marionette::quoted(link) + " (links: " + names +
                      ")");
  }
  const auto local = parse_number_list(text.substr(colon + 1, eq - colon - 1));
  const auto target = parse_number_list(text.substr(eq + 1));
  if (!local || local->size() != 3)
    return make_error("--pin: expected 3 numbers lx,ly,lz after 'LINK:', got " +
                      marionette::quoted(text.substr(colon + 1, eq - colon - 1)));
  if (!target || target->size() != 3)
    return make_error("--pin: expected 3 numbers wx,wy,wz after '=', got " +
                      marionette::quoted(text.substr(eq + 1)));
  // within the cap of every number a user gives
  for (const auto& part : {text.substr(colon + 1, eq - colon - 1), text.substr(eq + 1)})
    if (Result<std::vector<double>> v = parse_number_list_arg(part, "--pin", "a coordinate"); !v)
      return make_error(v.error());
  pin.p_body = body_point_from_frame(model, pin.link, Vec3((*local)[0], (*local)[1], (*local)[2]));
  pin.target = Vec3((*target)[0], (*target)[1], (*target)[2]);
  return pin;
}

}  // namespace marionette::cli
