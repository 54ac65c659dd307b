// Where a URDF <mesh filename> is (mesh_paths.hpp): package:// by folder name or package.xml, in
// --package-path, the URDF's folder and its parents, ROS_PACKAGE_PATH; relative and file:// names.
#include "marionette/formats/mesh_paths.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include "run_command.hpp"

namespace marionette {
namespace {

namespace fs = std::filesystem;

// A workspace: ws/src/robot_description/urdf/robot.urdf, ws/src/robot_meshes (package.xml names
// it "arm_meshes"), ws/other/tools/gripper (a folder named gripper, no package.xml).
struct Workspace {
  fs::path root = test::make_temp_dir("mesh_paths");
  fs::path urdf = root / "src/robot_description/urdf/robot.urdf";
  fs::path meshes = root / "src/robot_meshes";
  fs::path gripper = root / "other/tools/gripper";
  Workspace() {
    fs::create_directories(urdf.parent_path());
    fs::create_directories(meshes);
    fs::create_directories(gripper);
    std::ofstream(urdf) << "<robot name=\"r\"/>\n";
    std::ofstream(meshes / "package.xml") << "<?xml version=\"1.0\"?>\n<package format=\"3\">\n  "
                                             "<name> arm_meshes </name>\n</package>\n";
  }
};

fs::path resolved(std::string_view name, const Workspace& w, std::vector<fs::path> paths = {}) {
  Result<fs::path> p = resolve_mesh_path(name, w.urdf, paths);
  if (!p) {
    ADD_FAILURE() << name << ": " << p.error();
    return {};
  }
  return p->lexically_normal();
}

TEST(MeshPaths, RelativeAbsoluteAndFileUris) {
  const Workspace w;
  EXPECT_EQ(resolved("meshes/a.stl", w),
            (w.urdf.parent_path() / "meshes/a.stl").lexically_normal());
  EXPECT_EQ(resolved("../a.stl", w), (w.root / "src/robot_description/a.stl").lexically_normal());
  EXPECT_EQ(resolved("/abs/a.stl", w), fs::path("/abs/a.stl"));
  EXPECT_EQ(resolved("file:///abs/b.stl", w), fs::path("/abs/b.stl"));
}

TEST(MeshPaths, PackageIsTheUrdfsOwnFolderOrAParent) {
  const Workspace w;
  // robot_description is a parent of the URDF's folder, by its folder name
  EXPECT_EQ(resolved("package://robot_description/meshes/base.stl", w),
            (w.root / "src/robot_description/meshes/base.stl").lexically_normal());
  // robot_meshes is a folder in a parent (src), but named by its package.xml, not its folder
  Result<fs::path> by_folder = resolve_mesh_path("package://robot_meshes/x.stl", w.urdf, {});
  EXPECT_TRUE(by_folder.ok());  // src/robot_meshes is a folder of that name in a parent
  EXPECT_EQ(resolved("package://arm_meshes/link1.stl", w, {w.root / "src"}),
            (w.meshes / "link1.stl").lexically_normal());
}

TEST(MeshPaths, PackagePathSearchesBelowItsFolders) {
  const Workspace w;
  // gripper is three levels below the workspace: found through --package-path ws
  EXPECT_EQ(resolved("package://gripper/g.dae", w, {w.root}),
            (w.gripper / "g.dae").lexically_normal());
  // by package.xml name below a --package-path folder
  EXPECT_EQ(resolved("package://arm_meshes/m.stl", w, {w.root}),
            (w.meshes / "m.stl").lexically_normal());
}

TEST(MeshPaths, RosPackagePathIsSearchedLast) {
  const Workspace w;
  const fs::path elsewhere = test::make_temp_dir("ros_package_path");
  fs::create_directories(elsewhere / "pkgs/far_meshes");
  ::setenv("ROS_PACKAGE_PATH", ("/nonexistent:" + (elsewhere / "pkgs").string()).c_str(), 1);
  EXPECT_EQ(resolved("package://far_meshes/f.stl", w),
            (elsewhere / "pkgs/far_meshes/f.stl").lexically_normal());
  ::unsetenv("ROS_PACKAGE_PATH");
  const Result<fs::path> gone = resolve_mesh_path("package://far_meshes/f.stl", w.urdf, {});
  ASSERT_FALSE(gone.ok());
  EXPECT_EQ(gone.error(),
            "package 'far_meshes' not found (looked in --package-path, the URDF's folder and its "
            "parents, ROS_PACKAGE_PATH)");
}

TEST(MeshPaths, MalformedPackageUris) {
  const Workspace w;
  for (const char* bad : {"package://", "package://name", "package:///x.stl", "package://name/"}) {
    const Result<fs::path> p = resolve_mesh_path(bad, w.urdf, {});
    ASSERT_FALSE(p.ok()) << bad;
    EXPECT_NE(p.error().find("expected package://NAME/path"), std::string::npos) << p.error();
  }
}

}  // namespace
}  // namespace marionette
