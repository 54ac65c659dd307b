// Parsing of the values the subcommands take (--q, --pin, --com-xy, ...) and model lookup.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

#include "marionette/commandline/options.hpp"
#include "marionette/formats/load_options.hpp"
#include "marionette/formats/model.hpp"
#include "marionette/kinematics/constraints.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette::cli {

// Loads --model FILE. A bare name without a directory or extension ("arm2") that is not a file is
// looked up as a bundled model, models/NAME.model (or .urdf, .bvh).
Result<Model> load_model_arg(const std::string& value, const LoadOptions& options = {});

// The options every command that loads a model takes besides --model: --package-path DIR
// (repeatable: where URDF packages are) and --animation NAME|INDEX (which of an imported
// character's animations plays).
std::vector<OptionSpec> model_load_options();
// `specs` followed by model_load_options().
std::vector<OptionSpec> with_model_load_options(std::vector<OptionSpec> specs);

// Those options' values.
LoadOptions load_options_from(const ParsedArgs& args);

// Prints the loader's one-line notes (e.g. meshes replaced by capsules) to err, each as
// "marionette COMMAND: note: ...".
void print_notes(const Model& model, std::ostream& err, std::string_view command);

// The directory of the bundled models.
std::filesystem::path bundled_models_dir();

// The value of a number option: finite and within +-kMaxFileNumber (text.hpp: the cap every
// number a user gives keeps to, on the command line as in files), an angle in radians or with
// "deg" when `angle`; else "OPTION: expected WHAT, got 'TEXT'", with "(numbers are within +-1e9)"
// when it is a number beyond the cap.
Result<double> parse_number_arg(std::string_view text, std::string_view option,
                                std::string_view what, bool angle = false);

// Comma-separated numbers, each as parse_number_arg takes them ("" is an empty list).
Result<std::vector<double>> parse_number_list_arg(std::string_view text, std::string_view option,
                                                  std::string_view what, bool angle = false);

// "a,b,c" with exactly `count` numbers; `option` names the option in errors ("--q").
Result<std::vector<double>> parse_exact_list(std::string_view text, std::size_t count,
                                             std::string_view option, std::string_view what);

// LINK:lx,ly,lz=wx,wy,wz: a point on LINK given in the link's frame (a URDF robot's link frame,
// link_frames.hpp; else its body frame), and its world target. The Pin holds the point in the
// body frame. --pin and --hold both read this.
Result<Pin> parse_pin(std::string_view text, const Model& model);

}  // namespace marionette::cli
