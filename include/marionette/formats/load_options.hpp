// What a model's loader is told besides the file: where URDF packages are, which animation of
// an imported character plays.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace marionette {

struct LoadOptions {
  // Folders searched for `package://NAME/...` (--package-path, in order), before the URDF's own
  // folder and its parents and ROS_PACKAGE_PATH (mesh_paths.hpp).
  std::vector<std::filesystem::path> package_paths;
  // An imported character's animation to play, by name or by index ("0" is the first); "" plays
  // the first. One the file does not have is an error that lists those it has.
  std::string animation;
};

}  // namespace marionette
