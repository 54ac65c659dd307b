// The list of bundled characters behind the window's number keys (models/bundled.list).
//
// Format: one `KEY FILE` per line, KEY a digit 1..9, FILE relative to the list's directory; `#`
// starts a comment, blank lines are ignored. The list is read at run time, so characters can be
// added without rebuilding. A line whose file is missing, a malformed line or a repeated key is
// skipped with a one-line note "bundled.list:LINE: ..."; reading the list never fails as a whole
// except when the list itself cannot be read.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "marionette/numerics/result.hpp"

namespace marionette {

struct ModelListEntry {
  int key = 0;                 // 1..9
  std::string file;            // as written in the list, e.g. "arm2.model"
  std::filesystem::path path;  // the list's directory / file
};

struct ModelList {
  std::vector<ModelListEntry> entries;  // in key order, only lines whose file exists
  std::vector<std::string> notes;       // one line per skipped line

  // The entry for a number key, or nullptr.
  const ModelListEntry* find(int key) const;
};

// Parses list text; `dir` is the directory FILEs are relative to, `list_name` is used in notes.
// Existence of each file is checked on disk.
ModelList parse_model_list(std::string_view text, const std::filesystem::path& dir,
                           std::string_view list_name);

// Reads and parses a list file, or "PATH: cannot open (reason)".
Result<ModelList> load_model_list(const std::filesystem::path& list_path);

}  // namespace marionette
