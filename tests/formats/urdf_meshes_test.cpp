// A URDF's <mesh> visuals (urdf_meshes.cpp): loaded into Model::mesh where the URDF puts them,
// in their colours, riding on their links; a mesh that cannot be read keeps its capsules with a
// note; collision geometry is never drawn.
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <map>

#include "json.hpp"
#include "marionette/formats/model_file.hpp"
#include "marionette/formats/urdf_import.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

namespace fs = std::filesystem;

const std::string kMeshes = test::test_data_dir() + "/meshes/";

// The triangles of a binary STL file, read here byte by byte (three vertices each).
std::vector<Vec3> stl_vertices(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
  std::uint32_t count = 0;
  std::memcpy(&count, bytes.data() + 80, 4);
  std::vector<Vec3> out;
  for (std::uint32_t t = 0; t < count; ++t)
    for (int v = 0; v < 3; ++v) {
      float p[3];
      std::memcpy(p, bytes.data() + 84 + 50 * t + 12 + 12 * v, 12);
      out.emplace_back(p[0], p[1], p[2]);
    }
  return out;
}

// The rest world transform of every link, from tests/tools/urdf_fk.py (the URDF XML alone).
std::map<std::string, Mat4> reference_frames(const std::string& urdf) {
  const test::CommandResult r = test::run_command("python3 " + std::string(MARIONETTE_SOURCE_DIR) +
                                                  "/tests/tools/urdf_fk.py " + urdf);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::map<std::string, Mat4> out;
  const auto json = test::parse_json(r.out);
  if (!json) return out;
  for (const auto& [link, m] : json->items()) {
    const std::vector<double> v = m.template get<std::vector<double>>();
    Mat4 t(1.0);
    for (int c = 0; c < 4; ++c)
      for (int r2 = 0; r2 < 4; ++r2) t[c][r2] = v[static_cast<std::size_t>(4 * c + r2)];
    out[link] = t;
  }
  return out;
}

TEST(UrdfMeshes, TheMeshedArmDrawsEveryVisualWhereTheUrdfPutsIt) {
  const std::string urdf = test::models_dir() + "/meshed_arm.urdf";
  const Result<Model> m = load_model(urdf);
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_TRUE(m->notes.empty()) << m->notes.front();
  ASSERT_NE(m->mesh, nullptr);
  const SkinMesh& mesh = *m->mesh;
  const Skeleton& s = m->skeleton;
  EXPECT_EQ(mesh.link_count, s.link_count());
  // the mesh-only links' boxes are not drawn over their meshes
  EXPECT_TRUE(mesh.rigid_shapes.empty());

  // each link's STL triangles are there, placed by the URDF's rest frames
  const std::map<std::string, Mat4> frames = reference_frames(urdf);
  std::size_t stl_triangles = 0;
  for (const auto& entry : fs::directory_iterator(test::models_dir() + "/meshed_arm/meshes")) {
    if (entry.path().extension() != ".stl") continue;
    const std::string name = entry.path().stem().string();  // LINK_MATERIAL
    const std::string link = name.substr(0, name.rfind('_'));
    const int l = s.find_link(link);
    ASSERT_GE(l, 0) << link;
    const std::vector<Vec3> vertices = stl_vertices(entry.path());
    stl_triangles += vertices.size() / 3;
    // every STL vertex, placed, is a vertex of the mesh on that link (to float precision)
    for (std::size_t k = 0; k < vertices.size(); k += 17) {
      const Vec3 p(frames.at(link) * glm::dvec4(vertices[k], 1.0));
      double nearest = 1.0;
      for (std::size_t v = 0; v < mesh.positions.size(); ++v)
        if (mesh.bones[v][0] == l) nearest = std::min(nearest, norm(mesh.positions[v] - p));
      EXPECT_LT(nearest, 1e-6) << link << " vertex " << k;
    }
  }
  // plus the gripper's OBJ (its triangles counted from its "f" lines)
  std::ifstream obj(test::models_dir() + "/meshed_arm/meshes/hand.obj");
  std::size_t obj_triangles = 0;
  for (std::string line; std::getline(obj, line);) obj_triangles += line.rfind("f ", 0) == 0;
  EXPECT_EQ(mesh.triangle_count(), stl_triangles + obj_triangles);
  // weight 1 on one link per vertex
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    EXPECT_EQ(mesh.weights[v][0], 1.0);
    EXPECT_EQ(mesh.weights[v][1], 0.0);
  }
}

// A temporary robot: links "base" (a mesh) and "arm" (given visuals), the meshes copied in.
struct Robot {
  fs::path dir = test::make_temp_dir("urdf_meshes");
  fs::path urdf = dir / "robot.urdf";
  explicit Robot(const std::string& arm_visuals, const std::string& base_extra = "") {
    fs::create_directories(dir / "meshes");
    for (const char* f : {"tetrahedron.stl", "two_colours.obj", "two_colours.mtl"})
      fs::copy_file(kMeshes + f, dir / "meshes" / f);
    std::ofstream(urdf)
        << "<robot name=\"r\">\n  <material name=\"green\"><color rgba=\"0 1 0 1\"/></material>\n"
           "  <link name=\"base\">"
        << base_extra << "</link>\n  <link name=\"arm\">" << arm_visuals
        << "</link>\n  <joint name=\"j\" type=\"continuous\"><parent link=\"base\"/><child "
           "link=\"arm\"/><origin xyz=\"0 0 1\" rpy=\"0 0 "
           "1.5707963267948966\"/></joint>\n</robot>\n";
  }
};

std::string mesh_visual(const std::string& file, const std::string& extra = "",
                        const std::string& material = "") {
  return "<visual><geometry><mesh filename=\"" + file + "\"" + extra + "/></geometry>" + material +
         "</visual>";
}

TEST(UrdfMeshes, StlTakesTheUrdfColourObjKeepsItsOwn) {
  const Robot r(mesh_visual("meshes/tetrahedron.stl", "", "<material name=\"green\"/>") +
                    mesh_visual("meshes/two_colours.obj", "", "<material name=\"green\"/>"),
                "");
  const Result<Model> m = load_model(r.urdf);
  ASSERT_TRUE(m.ok()) << m.error();
  ASSERT_NE(m->mesh, nullptr);
  std::size_t green = 0, red = 0, blue = 0;
  for (const Vec3& c : m->mesh->colors) {
    green += c == Vec3(0, 1, 0);
    red += c == Vec3(1, 0, 0);
    blue += c == Vec3(0, 0, 1);
  }
  EXPECT_GT(green, 0u);
  EXPECT_EQ(red, 3u);
  EXPECT_EQ(blue, 3u);
  EXPECT_EQ(green + red + blue, m->mesh->vertex_count());
}

TEST(UrdfMeshes, ScaleAndOriginPlaceTheMesh) {
  // the tetrahedron's corner (1 0 0), scaled by 2 and mirrored in y, in the arm's frame (turned
  // 90 degrees about z, 1 m up): arm (2 0 0) -> world (0 2 1); a mirror turns the winding
  const Robot r(mesh_visual("meshes/tetrahedron.stl", " scale=\"2 -2 2\""));
  const Result<Model> m = load_model(r.urdf);
  ASSERT_TRUE(m.ok()) << m.error();
  ASSERT_NE(m->mesh, nullptr);
  const SkinMesh& mesh = *m->mesh;
  bool found = false;
  for (const Vec3& p : mesh.positions) found = found || norm(p - Vec3(0, 2, 1)) < 1e-9;
  EXPECT_TRUE(found);
  // still wound outwards: each face's winding normal agrees with its vertex normals
  for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
    const Vec3 &a = mesh.positions[mesh.indices[t]], &b = mesh.positions[mesh.indices[t + 1]],
               &c = mesh.positions[mesh.indices[t + 2]];
    EXPECT_GT(dot(cross(b - a, c - a), mesh.normals[mesh.indices[t]]), 0.0);
  }
  // the arm is drawn only with the mesh: a box around it in the link frame stands in for it
  const Link& arm = m->skeleton.link(m->skeleton.find_link("arm"));
  ASSERT_EQ(arm.shapes.size(), 1u);
  EXPECT_EQ(arm.shapes[0].type, ShapeType::kBox);
  EXPECT_NEAR(arm.shapes[0].size.x, 2.0, 1e-9);
  EXPECT_NEAR(arm.shapes[0].size.y, 2.0, 1e-9);
}

TEST(UrdfMeshes, AMeshThatCannotBeReadKeepsItsCapsulesWithANote) {
  const Robot r(mesh_visual("meshes/missing.stl") + mesh_visual("meshes/tetrahedron.stl"),
                mesh_visual("meshes/two_colours.mtl"));
  const Result<Model> m = load_model(r.urdf);
  ASSERT_TRUE(m.ok()) << m.error();
  ASSERT_EQ(m->notes.size(), 2u);
  EXPECT_NE(m->notes[0].find("robot.urdf:3: mesh 'meshes/two_colours.mtl' not drawn: " +
                             (r.dir / "meshes/two_colours.mtl").string() +
                             ": unsupported mesh format '.mtl'"),
            std::string::npos)
      << m->notes[0];
  EXPECT_NE(m->notes[0].find("link 'base' is drawn as capsules"), std::string::npos);
  EXPECT_NE(m->notes[1].find("mesh 'meshes/missing.stl' not drawn: " +
                             (r.dir / "meshes/missing.stl").string() + ": cannot open"),
            std::string::npos)
      << m->notes[1];
  // the arm's tetrahedron is drawn; the base keeps its capsule (drawn beside the mesh)
  ASSERT_NE(m->mesh, nullptr);
  EXPECT_EQ(m->mesh->triangle_count(), 4u);
  const int base = m->skeleton.find_link("base");
  ASSERT_FALSE(m->skeleton.link(base).shapes.empty());
  EXPECT_EQ(m->skeleton.link(base).shapes[0].type, ShapeType::kCapsule);
  EXPECT_TRUE(is_rigid_shape(*m->mesh, base, 0));
}

TEST(UrdfMeshes, CollisionGeometryIsNotDrawn) {
  const Robot r(
      "<collision><geometry><mesh filename=\"meshes/tetrahedron.stl\"/></geometry>"
      "</collision><collision><geometry><box size=\"1 1 1\"/></geometry></collision>");
  const Result<Model> m = load_model(r.urdf);
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->mesh, nullptr);
  EXPECT_TRUE(m->notes.empty());
  EXPECT_TRUE(m->skeleton.link(m->skeleton.find_link("arm")).shapes.empty());
}

TEST(UrdfMeshes, PackagePathsComeFromTheLoadOptions) {
  const Robot r(mesh_visual("package://far_away/tetrahedron.stl"));
  const fs::path elsewhere = test::make_temp_dir("far_away_parent");
  fs::create_directories(elsewhere / "far_away");
  fs::copy_file(kMeshes + "tetrahedron.stl", elsewhere / "far_away/tetrahedron.stl");
  const Result<Model> without = load_model(r.urdf);
  ASSERT_TRUE(without.ok());
  EXPECT_EQ(without->mesh, nullptr);
  LoadOptions options;
  options.package_paths = {elsewhere};
  const Result<Model> with = load_model(r.urdf, options);
  ASSERT_TRUE(with.ok());
  ASSERT_NE(with->mesh, nullptr);
  EXPECT_EQ(with->mesh->triangle_count(), 4u);
}

}  // namespace
}  // namespace marionette
