// Mesh files read for URDF visuals (mesh_import.hpp): STL, OBJ with MTL colours, Collada with its
// units and without its up axis, glTF with its linear colours; and bad files refused in one line.
#include "marionette/formats/mesh_import.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "run_command.hpp"

namespace marionette {
namespace {

const std::string kMeshes = test::test_data_dir() + "/meshes/";
const Vec3 kFallback{0.25, 0.5, 0.75};
constexpr double kTight = 1e-6;

bool has_vertex(const TriangleMesh& m, const Vec3& p) {
  for (const Vec3& v : m.positions)
    if (norm(v - p) < kTight) return true;
  return false;
}

void expect_unit_normals(const TriangleMesh& m) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  for (const Vec3& n : m.normals) EXPECT_NEAR(norm(n), 1.0, 1e-9);
}

TEST(MeshImport, StlTetrahedronInTheFallbackColour) {
  const Result<TriangleMesh> m = load_mesh_file(kMeshes + "tetrahedron.stl", kFallback);
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->triangle_count(), 4u);
  for (const Vec3& p : {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(0, 0, 1)})
    EXPECT_TRUE(has_vertex(*m, p)) << p.x << " " << p.y << " " << p.z;
  for (const Vec3& c : m->colors) EXPECT_EQ(c, kFallback);  // STL has no colours
  expect_unit_normals(*m);
  // the tetrahedron's edges are all sharper than the smoothing angle: every facet keeps its own
  // normal, pointing away from the centroid
  const Vec3 centroid(0.25);
  for (std::size_t t = 0; t < m->indices.size(); t += 3) {
    const Vec3 &a = m->positions[m->indices[t]], &b = m->positions[m->indices[t + 1]],
               &c = m->positions[m->indices[t + 2]];
    const Vec3 facet = cross(b - a, c - a);
    EXPECT_GT(dot(facet, (a + b + c) / 3.0 - centroid), 0.0) << "wound outwards";
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(dot(m->normals[m->indices[t + k]], facet / norm(facet)), 1.0, 1e-6);
  }
}

TEST(MeshImport, ObjTakesItsMtlColours) {
  const Result<TriangleMesh> m = load_mesh_file(kMeshes + "two_colours.obj", kFallback);
  ASSERT_TRUE(m.ok()) << m.error();
  ASSERT_EQ(m->triangle_count(), 2u);
  std::set<std::array<double, 3>> colours;
  for (const Vec3& c : m->colors) colours.insert({c.x, c.y, c.z});
  EXPECT_EQ(colours, (std::set<std::array<double, 3>>{{1, 0, 0}, {0, 0, 1}}));
  // the red triangle is the one in the z = 0 plane
  for (std::size_t t = 0; t < m->indices.size(); t += 3) {
    const Vec3& colour = m->colors[m->indices[t]];
    double z = 0.0;
    for (int k = 0; k < 3; ++k) z += std::abs(m->positions[m->indices[t + k]].z);
    EXPECT_EQ(colour.x == 1.0, z == 0.0);
  }
}

TEST(MeshImport, ColladaUnitsAppliedUpAxisIgnored) {
  // the file: centimetres (<unit meter="0.01">), Z_UP, a triangle (0 0 0) (100 0 0) (0 0 100)
  const Result<TriangleMesh> m = load_mesh_file(kMeshes + "triangle_cm_zup.dae", kFallback);
  ASSERT_TRUE(m.ok()) << m.error();
  ASSERT_EQ(m->triangle_count(), 1u);
  EXPECT_TRUE(has_vertex(*m, {1, 0, 0}));
  EXPECT_TRUE(has_vertex(*m, {0, 0, 1}));  // not turned to y-up: ROS meshes are z-up already
  for (const Vec3& c : m->colors) {
    EXPECT_NEAR(c.x, 0.8, 1e-6);
    EXPECT_NEAR(c.y, 0.1, 1e-6);
  }
}

TEST(MeshImport, GltfNodeTransformAndLinearColour) {
  const Result<TriangleMesh> m = load_mesh_file(kMeshes + "triangle_blue.gltf", kFallback);
  ASSERT_TRUE(m.ok()) << m.error();
  ASSERT_EQ(m->triangle_count(), 1u);
  EXPECT_TRUE(has_vertex(*m, {1, 0, 2}));  // the node's translation (0 0 2) applied
  // baseColorFactor 0.2 0.5 1.0 is linear: sRGB 0.4845 0.7354 1.0 (the sRGB curve by hand)
  for (const Vec3& c : m->colors) {
    EXPECT_NEAR(c.x, 1.055 * std::pow(0.2, 1 / 2.4) - 0.055, 1e-6);
    EXPECT_NEAR(c.y, 1.055 * std::pow(0.5, 1 / 2.4) - 0.055, 1e-6);
    EXPECT_NEAR(c.z, 1.0, 1e-6);
  }
}

// Files that are not meshes, or broken ones: one line naming the file, nothing returned.
TEST(MeshImport, BadFilesAreOneLineNamingTheFile) {
  const std::string dir = test::make_temp_dir("bad_meshes");
  const auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name, std::ios::binary) << text;
    return dir + "/" + name;
  };
  const std::string models = "/usr/share/assimp/models/";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {write("empty.stl", ""), "cannot read"},
      {write("garbage.obj", std::string("\x89PNG\r\n\x1a\n\0\0", 10)), "cannot read"},
      {dir + "/missing.stl", "cannot open"},
      {dir, "is a directory"},
      {models + "invalid/malformed.obj", "cannot read"},
      {models + "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "not finite"},
      {models + "glTF2/wrongTypes/badArray.gltf", "cannot read"},
      // assimp reads this one for a minute, allocating: refused by its extension
      {models + "invalid/OutOfMemory.off", "unsupported mesh format '.off'"},
  };
  for (const auto& [path, what] : cases) {
    const Result<TriangleMesh> m = load_mesh_file(path, kFallback);
    ASSERT_FALSE(m.ok()) << path;
    EXPECT_EQ(m.error().rfind(path + ": ", 0), 0u) << m.error();
    EXPECT_NE(m.error().find(what), std::string::npos) << m.error();
    EXPECT_EQ(m.error().find('\n'), std::string::npos) << m.error();
  }
}

// A file assimp repairs as it reads (it drops the faces whose indices are out of range) gives a
// whole mesh: every index names a vertex.
TEST(MeshImport, RepairedFilesAreWhole) {
  const std::string file = "/usr/share/assimp/models/glTF2/IndexOutOfRange/IndexOutOfRange.gltf";
  const Result<TriangleMesh> m = load_mesh_file(file, kFallback);
  ASSERT_TRUE(m.ok()) << m.error();
  for (const std::uint32_t i : m->indices) EXPECT_LT(i, m->positions.size());
}

}  // namespace
}  // namespace marionette
