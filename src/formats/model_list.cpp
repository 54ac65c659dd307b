#include "marionette/formats/model_list.hpp"

#include <algorithm>

#include "marionette/formats/file_io.hpp"
#include "marionette/formats/text.hpp"

namespace marionette {

const ModelListEntry* ModelList::find(int key) const {
  for (const ModelListEntry& e : entries)
    if (e.key == key) return &e;
  return nullptr;
}

ModelList parse_model_list(std::string_view text, const std::filesystem::path& dir,
                           std::string_view list_name) {
  ModelList list;
  int line_number = 0;
  std::size_t pos = 0;
  while (pos <= text.size()) {
    const std::size_t end = text.find('\n', pos);
    const std::string_view line =
        text.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    ++line_number;
    pos = end == std::string_view::npos ? text.size() + 1 : end + 1;

    const std::vector<std::string_view> tokens = split_tokens(line);
    if (tokens.empty()) continue;
    const std::string where = std::string(list_name) + ":" + std::to_string(line_number) + ": ";
    if (tokens.size() != 2 || tokens[0].size() != 1 || tokens[0][0] < '1' || tokens[0][0] > '9') {
      list.notes.push_back(where + "expected 'KEY FILE' with KEY 1..9, skipped");
      continue;
    }
    const int key = tokens[0][0] - '0';
    const std::string file(tokens[1]);
    if (list.find(key)) {
      list.notes.push_back(where + "key " + std::to_string(key) + " is already taken, '" + file +
                           "' skipped");
      continue;
    }
    const std::filesystem::path path = dir / file;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      list.notes.push_back(where + "'" + file + "' (key " + std::to_string(key) +
                           ") is missing, skipped");
      continue;
    }
    list.entries.push_back({key, file, path});
  }
  std::sort(list.entries.begin(), list.entries.end(),
            [](const ModelListEntry& a, const ModelListEntry& b) { return a.key < b.key; });
  return list;
}

Result<ModelList> load_model_list(const std::filesystem::path& list_path) {
  Result<std::string> text = read_file(list_path);
  if (!text) return make_error(text.error());
  return parse_model_list(*text, list_path.parent_path(), list_path.filename().string());
}

}  // namespace marionette
