// URDF mesh file names to paths: package://, file:// and relative names (mesh_paths.hpp).
#include "marionette/formats/mesh_paths.hpp"

#include <tinyxml2.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "marionette/formats/text.hpp"

namespace marionette {
namespace {

namespace fs = std::filesystem;

// package.xml files larger than this are not read (a real one is a few kilobytes).
constexpr std::uintmax_t kMaxPackageXmlBytes = 1 << 20;

// The <name> of DIR/package.xml, or "" if there is none.
std::string package_xml_name(const fs::path& dir) {
  std::error_code ec;
  const fs::path xml = dir / "package.xml";
  if (!fs::is_regular_file(xml, ec) || fs::file_size(xml, ec) > kMaxPackageXmlBytes) return "";
  tinyxml2::XMLDocument doc;
  if (doc.LoadFile(xml.string().c_str()) != tinyxml2::XML_SUCCESS) return "";
  const tinyxml2::XMLElement* package = doc.FirstChildElement("package");
  const tinyxml2::XMLElement* name = package ? package->FirstChildElement("name") : nullptr;
  if (!name || !name->GetText()) return "";
  std::string text = name->GetText();
  text.erase(0, text.find_first_not_of(" \t\r\n"));
  text.erase(text.find_last_not_of(" \t\r\n") + 1);
  return text;
}

// Whether DIR is package NAME: named so, or its package.xml says so.
bool is_package(const fs::path& dir, std::string_view name) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return false;
  const fs::path normal = dir.lexically_normal();
  const fs::path last =
      normal.filename().empty() ? normal.parent_path().filename() : normal.filename();
  return last == fs::path(name) || package_xml_name(dir) == name;
}

// DIR itself or a folder below it (breadth first, at most `depth` levels, hidden folders skipped).
fs::path search_below(const fs::path& dir, std::string_view name, int depth) {
  if (is_package(dir, name)) return dir;
  std::vector<fs::path> level{dir};
  for (int d = 0; d < depth && !level.empty(); ++d) {
    std::vector<fs::path> next;
    for (const fs::path& folder : level) {
      std::error_code ec;
      for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
        const fs::path child = it->path();
        if (child.filename().string().starts_with(".") || !it->is_directory(ec)) continue;
        if (is_package(child, name)) return child;
        next.push_back(child);
      }
    }
    level = std::move(next);
  }
  return {};
}

// The folders of ROS_PACKAGE_PATH.
std::vector<fs::path> ros_package_path() {
  std::vector<fs::path> out;
  const char* env = std::getenv("ROS_PACKAGE_PATH");
  if (!env) return out;
  const std::string text = env;
  for (std::size_t pos = 0; pos <= text.size();) {
    const std::size_t colon = std::min(text.find(':', pos), text.size());
    if (colon > pos) out.emplace_back(text.substr(pos, colon - pos));
    pos = colon + 1;
  }
  return out;
}

}  // namespace

fs::path find_package_folder(std::string_view name, const fs::path& urdf_file,
                             std::span<const fs::path> package_paths) {
  for (const fs::path& p : package_paths)
    if (fs::path found = search_below(p, name, kMaxPackageDepth); !found.empty()) return found;
  // the URDF's folder and its parents: each one itself, or a folder NAME in it
  std::error_code ec;
  fs::path dir = fs::absolute(urdf_file, ec).parent_path();
  for (int guard = 0; !dir.empty() && guard < 256; ++guard) {
    if (is_package(dir, name)) return dir;
    if (is_package(dir / fs::path(name), name)) return dir / fs::path(name);
    if (dir == dir.parent_path()) break;
    dir = dir.parent_path();
  }
  for (const fs::path& p : ros_package_path())
    if (fs::path found = search_below(p, name, kMaxPackageDepth); !found.empty()) return found;
  return {};
}

Result<fs::path> resolve_mesh_path(std::string_view filename, const fs::path& urdf_file,
                                   std::span<const fs::path> package_paths) {
  constexpr std::string_view kPackage = "package://", kFile = "file://";
  if (filename.starts_with(kPackage)) {
    const std::string_view rest = filename.substr(kPackage.size());
    const std::size_t slash = rest.find('/');
    if (slash == 0 || slash == std::string_view::npos || slash + 1 == rest.size())
      return make_error("expected package://NAME/path, got " + marionette::quoted(filename));
    const std::string_view name = rest.substr(0, slash);
    const fs::path folder = find_package_folder(name, urdf_file, package_paths);
    if (folder.empty())
      return make_error("package " + marionette::quoted(name) +
                        " not found (looked in --package-path, the URDF's folder and its "
                        "parents, ROS_PACKAGE_PATH)");
    return folder / fs::path(rest.substr(slash + 1));
  }
  if (filename.starts_with(kFile)) return fs::path(filename.substr(kFile.size()));
  const fs::path path(filename);
  if (path.is_absolute()) return path;
  return urdf_file.parent_path() / path;
}

}  // namespace marionette
