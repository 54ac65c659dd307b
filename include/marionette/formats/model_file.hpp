// Marionette's own model format (.model): a line-based text file, documented with a complete
// example in models/README.md.
//
// Loading never returns a half-built model: the result is a whole Model or one error line
// "FILE:LINE: what was expected". Writing produces text that loads back to the same skeleton
// (numbers are written with enough digits to be read back exactly).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "marionette/formats/load_options.hpp"
#include "marionette/formats/model.hpp"
#include "marionette/numerics/result.hpp"

namespace marionette {

// Parses model text; `file_name` is only used in error messages and Model::source.
Result<Model> parse_model(std::string_view text, std::string_view file_name);

// The model as .model text.
std::string format_model(const Model& model);

// Reads a .model file.
Result<Model> load_model_file(const std::filesystem::path& path);

// Writes a .model file atomically (temporary file, then rename): on failure the old file is intact.
Result<void> save_model_file(const Model& model, const std::filesystem::path& path);

// Loads any supported character file, chosen by extension: .model, .urdf (urdf_import.hpp),
// .bvh (bvh.hpp: the skeleton, and its motion as Model::clip), or a skinned character's
// .gltf, .glb, .fbx, .dae or .x (character_import.hpp).
Result<Model> load_model(const std::filesystem::path& path, const LoadOptions& options = {});

}  // namespace marionette
