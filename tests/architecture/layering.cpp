// The layering check (layering.hpp).
#include "layering.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

namespace marionette::architecture {
namespace {

namespace fs = std::filesystem;

// The layers `layer` reaches through any number of arrows (not itself).
std::set<std::string> below(const LayerTable& table, const std::string& layer) {
  std::set<std::string> out;
  std::vector<std::string> todo(table.uses.at(layer).begin(), table.uses.at(layer).end());
  while (!todo.empty()) {
    const std::string l = todo.back();
    todo.pop_back();
    if (!out.insert(l).second || !table.has(l)) continue;
    todo.insert(todo.end(), table.uses.at(l).begin(), table.uses.at(l).end());
  }
  return out;
}

bool is_test(const std::string& path) {
  return path.rfind("tests/", 0) == 0;
}

// Whether a test of layer `from` may include headers of `to`: its own layer or any below it.
bool test_allows(const LayerTable& table, const std::string& from, const std::string& to) {
  return from == to || below(table, from).count(to) != 0;
}

std::vector<std::string> words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// The quoted file name of an `#include "..."` line, or "" if the line is not one.
std::string quoted_include(const std::string& line) {
  std::size_t i = line.find_first_not_of(" \t");
  if (i == std::string::npos || line[i] != '#') return "";
  i = line.find_first_not_of(" \t", i + 1);
  if (i == std::string::npos || line.compare(i, 7, "include") != 0) return "";
  i = line.find_first_not_of(" \t", i + 7);
  if (i == std::string::npos || line[i] != '"') return "";
  const std::size_t end = line.find('"', i + 1);
  return end == std::string::npos ? "" : line.substr(i + 1, end - i - 1);
}

// "marionette/LAYER/x.hpp" -> LAYER, else "".
std::string public_layer(const std::string& target) {
  const std::string prefix = "marionette/";
  if (target.rfind(prefix, 0) != 0) return "";
  const std::size_t slash = target.find('/', prefix.size());
  if (slash == std::string::npos || target.find('/', slash + 1) != std::string::npos) return "";
  const std::string layer = target.substr(prefix.size(), slash - prefix.size());
  for (const char c : layer)
    if (!(c >= 'a' && c <= 'z') && c != '_') return "";
  return layer;
}

std::string join(const std::set<std::string>& items) {
  std::string out;
  for (const std::string& s : items) out += (out.empty() ? "" : " ") + s;
  return out;
}

}  // namespace

bool LayerTable::allows(const std::string& from, const std::string& to) const {
  return from == to || (has(from) && uses.at(from).count(to) != 0);
}

LayerTable parse_layer_table(const std::string& cmake_text, std::vector<std::string>& errors) {
  LayerTable table;
  const std::size_t start = cmake_text.find("set(MARIONETTE_LAYER_TABLE");
  if (start == std::string::npos) {
    errors.push_back("cmake/layers.cmake: no set(MARIONETTE_LAYER_TABLE ...)");
    return table;
  }
  const std::size_t end = cmake_text.find(')', start);
  const std::string body = cmake_text.substr(start, end - start);
  for (std::size_t open = body.find('"'); open != std::string::npos;) {
    const std::size_t close = body.find('"', open + 1);
    if (close == std::string::npos) break;
    const std::string text = body.substr(open + 1, close - open - 1);
    open = body.find('"', close + 1);
    const std::size_t colon = text.find(':');
    const std::vector<std::string> name = words(text.substr(0, colon));
    if (colon == std::string::npos || name.size() != 1) {
      errors.push_back("cmake/layers.cmake: row \"" + text + "\" is not \"layer : below...\"");
      continue;
    }
    std::set<std::string> uses;
    for (const std::string& u : words(text.substr(colon + 1))) {
      if (!table.has(u))
        errors.push_back("cmake/layers.cmake: " + name[0] + " uses '" + u +
                         "', which is not a layer listed before it");
      uses.insert(u);
    }
    table.order.push_back(name[0]);
    table.uses[name[0]] = uses;
  }
  return table;
}

std::optional<std::string> layer_of(const std::string& path) {
  const std::vector<std::pair<std::string, std::string>> roots = {{"include/marionette/", ""},
                                                                  {"src/", ""},
                                                                  {"tests/support/", "formats"},
                                                                  {"tests/reliability/", "cli"},
                                                                  {"tests/", ""}};
  for (const auto& [root, fixed] : roots) {
    if (path.rfind(root, 0) != 0) continue;
    if (!fixed.empty()) return fixed;
    const std::string rest = path.substr(root.size());
    const std::size_t slash = rest.find('/');
    if (slash == std::string::npos) return std::nullopt;  // a file at the root (sanitizer options)
    return rest.substr(0, slash);
  }
  return std::nullopt;
}

std::vector<Violation> check_includes(
    const LayerTable& table, const std::vector<SourceFile>& files,
    const std::map<std::string, std::set<std::string>>& private_headers) {
  std::set<std::string> paths;
  for (const SourceFile& f : files) paths.insert(f.path);
  std::vector<Violation> out;
  for (const SourceFile& f : files) {
    const std::optional<std::string> from = layer_of(f.path);
    if (!from) continue;
    const bool test = is_test(f.path);
    if (!table.has(*from)) {
      if (!test)
        out.push_back({f.path + ":1: folder '" + *from + "' is not a layer of cmake/layers.cmake"});
      continue;
    }
    std::istringstream in(f.text);
    int line_number = 0;
    for (std::string line; std::getline(in, line);) {
      ++line_number;
      const std::string target = quoted_include(line);
      if (target.empty()) continue;
      const std::string where = f.path + ":" + std::to_string(line_number) + ": ";
      if (const std::string to = public_layer(target); !to.empty()) {
        if (!table.has(to)) {
          out.push_back({where + "includes \"" + target + "\" of '" + to + "', not a layer"});
        } else if (test ? !test_allows(table, *from, to) : !table.allows(*from, to)) {
          out.push_back({where + *from + " may not include " + to + " (\"" + target +
                         "\"; cmake/layers.cmake: " + *from + " may use " +
                         join(table.uses.at(*from)) + ")"});
        }
        continue;
      }
      // a bare name: beside the file first (its own folder), then a private header of src/
      const std::string beside = fs::path(f.path).parent_path().append(target).lexically_normal();
      if (paths.count(beside) || target.find('/') != std::string::npos) continue;
      const auto owners = private_headers.find(target);
      if (owners == private_headers.end()) continue;  // generated or third-party ("glad/gl.h")
      bool allowed = false;
      for (const std::string& owner : owners->second)
        allowed = allowed || owner == *from || (test && test_allows(table, *from, owner));
      if (!allowed)
        out.push_back({where + "includes \"" + target + "\", a private header of " +
                       join(owners->second) + " (only that layer" +
                       (test ? " and the layers above it" : "") + " may)"});
    }
  }
  return out;
}

std::vector<std::string> unused_arrows(const LayerTable& table,
                                       const std::vector<SourceFile>& files) {
  std::map<std::string, std::set<std::string>> used;
  for (const SourceFile& f : files) {
    const std::optional<std::string> from = layer_of(f.path);
    if (!from || is_test(f.path)) continue;
    std::istringstream in(f.text);
    for (std::string line; std::getline(in, line);)
      if (const std::string to = public_layer(quoted_include(line)); !to.empty())
        used[*from].insert(to);
  }
  std::vector<std::string> out;
  for (const std::string& layer : table.order)
    for (const std::string& to : table.uses.at(layer))
      if (!used[layer].count(to))
        out.push_back("cmake/layers.cmake: " + layer + " may use " + to + ", but nothing in src/" +
                      layer + " or include/marionette/" + layer + " includes it");
  return out;
}

std::vector<std::string> check_drawing(const LayerTable& table, const std::string& markdown,
                                       const std::string& file_name) {
  const std::string begin = "<!-- layers:begin -->", end = "<!-- layers:end -->";
  const std::size_t b = markdown.find(begin), e = markdown.find(end);
  if (b == std::string::npos || e == std::string::npos || e < b)
    return {file_name + ": no layer drawing between " + begin + " and " + end};
  std::vector<std::string> out;
  std::map<std::string, std::set<std::string>> drawn;
  std::istringstream in(markdown.substr(b + begin.size(), e - b - begin.size()));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> w = words(line);
    if (w.empty() || w[0].rfind("```", 0) == 0) continue;
    if (!table.has(w[0])) {
      out.push_back(file_name + ": the drawing's line \"" + line + "\" is not \"LAYER -> ...\"");
      continue;
    }
    std::set<std::string> uses;
    if (w.size() > 1) {
      if (w[1] != "->") {
        out.push_back(file_name + ": the drawing's line \"" + line + "\" has no \"->\"");
        continue;
      }
      uses.insert(w.begin() + 2, w.end());
    }
    drawn[w[0]] = uses;
  }
  for (const std::string& layer : table.order) {
    const auto d = drawn.find(layer);
    if (d == drawn.end()) {
      out.push_back(file_name + ": the drawing leaves out the layer " + layer);
    } else if (d->second != table.uses.at(layer)) {
      out.push_back(file_name + ": the drawing has " + layer + " -> " + join(d->second) +
                    ", cmake/layers.cmake has " + layer + " -> " + join(table.uses.at(layer)));
    }
  }
  return out;
}

std::vector<SourceFile> read_tree(const fs::path& root) {
  std::vector<SourceFile> files;
  for (const char* top : {"src", "include", "tests"}) {
    for (const auto& entry : fs::recursive_directory_iterator(root / top)) {
      const std::string ext = entry.path().extension().string();
      if (!entry.is_regular_file() || (ext != ".cpp" && ext != ".hpp")) continue;
      std::ifstream f(entry.path());
      std::stringstream text;
      text << f.rdbuf();
      files.push_back({fs::relative(entry.path(), root).generic_string(), text.str()});
    }
  }
  std::sort(files.begin(), files.end(),
            [](const SourceFile& a, const SourceFile& b) { return a.path < b.path; });
  return files;
}

}  // namespace marionette::architecture
