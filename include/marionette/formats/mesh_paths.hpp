// Where a URDF's <mesh filename> is on disk.
//
//   package://NAME/rest   the package folder of NAME, then rest. A folder is package NAME if it
//                         is named NAME or holds a package.xml whose <name> is NAME. Searched in
//                         order: each --package-path folder (the folder itself, then folders
//                         below it, at most kMaxPackageDepth deep); the URDF's folder and each of
//                         its parents (the folder itself, or a folder NAME in it); then each
//                         folder of ROS_PACKAGE_PATH (colon-separated), as --package-path.
//   file:///abs/path      that absolute path
//   anything else         relative to the URDF's folder (or absolute)
#pragma once

#include <filesystem>
#include <span>
#include <string_view>

#include "marionette/numerics/result.hpp"

namespace marionette {

// How deep below a package path folder packages are looked for.
constexpr int kMaxPackageDepth = 4;

// The file a <mesh filename> names. Errors say what was searched:
// "package 'arm_meshes' not found (looked in --package-path, the URDF's folder and its parents,
// ROS_PACKAGE_PATH)".
Result<std::filesystem::path> resolve_mesh_path(
    std::string_view filename, const std::filesystem::path& urdf_file,
    std::span<const std::filesystem::path> package_paths);

// The package folder of NAME (the search above), or an empty path.
std::filesystem::path find_package_folder(std::string_view name,
                                          const std::filesystem::path& urdf_file,
                                          std::span<const std::filesystem::path> package_paths);

}  // namespace marionette
