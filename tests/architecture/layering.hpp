// The layering check behind tests/architecture/layering_test.cpp: the table of cmake/layers.cmake,
// the includes of every source, header and test, and the layer drawings of README.md and
// report.md, compared with each other. Pure functions over text, so the checks themselves can be
// tested on made-up files.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace marionette::architecture {

// The layers, lowest first, and what each may use.
struct LayerTable {
  std::vector<std::string> order;
  std::map<std::string, std::set<std::string>> uses;

  bool has(const std::string& layer) const { return uses.count(layer) != 0; }
  // whether code of `from` may include headers of `to` (its own layer, or one it may use)
  bool allows(const std::string& from, const std::string& to) const;
};

// Reads the MARIONETTE_LAYER_TABLE rows ("name : below..." in quotes) of cmake/layers.cmake.
// Errors (a malformed row, a layer using one not listed before it) go to `errors`.
LayerTable parse_layer_table(const std::string& cmake_text, std::vector<std::string>& errors);

// One file of the tree: its path relative to the repository root, and its text.
struct SourceFile {
  std::string path;
  std::string text;
};

// The layer a file belongs to, from its path: src/LAYER/..., include/marionette/LAYER/...,
// tests/LAYER/...; tests/support counts as `formats` (it loads the fixture characters), and
// tests/reliability as `cli` (it drives the executable). nullopt for files outside the layers.
std::optional<std::string> layer_of(const std::string& path);

// An include that crosses an arrow the table does not have, as "file:line: ...".
struct Violation {
  std::string message;
};

// Checks every `#include "..."` of `files` against the table. A public header
// "marionette/LAYER/x.hpp" belongs to LAYER; a bare "x.hpp" is looked up beside the including
// file, then among the private headers of src/ (`private_headers`: file name -> layers having
// one). Sources and headers may include only their own layer's private headers; tests may
// include those of their layer and of the layers below it.
std::vector<Violation> check_includes(
    const LayerTable& table, const std::vector<SourceFile>& files,
    const std::map<std::string, std::set<std::string>>& private_headers);

// The arrows of the table that no source or header of the layer uses, as "cmake/layers.cmake:
// ...": the libraries link exactly what their code includes.
std::vector<std::string> unused_arrows(const LayerTable& table,
                                       const std::vector<SourceFile>& files);

// The drawing between "<!-- layers:begin -->" and "<!-- layers:end -->" in a Markdown text: one
// line per layer, "NAME -> below below ..." (or "NAME" alone), in any order. Errors: no block, a
// line that is not a layer, a layer missing, an arrow added or left out.
std::vector<std::string> check_drawing(const LayerTable& table, const std::string& markdown,
                                       const std::string& file_name);

// Every .cpp and .hpp under `root`'s src/, include/ and tests/ (paths relative to root).
std::vector<SourceFile> read_tree(const std::filesystem::path& root);

}  // namespace marionette::architecture
