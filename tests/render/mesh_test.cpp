#include "mesh.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace marionette::render {
namespace {

glm::vec3 position(const MeshData& m, std::uint32_t i) {
  return {m.vertices[6 * i], m.vertices[6 * i + 1], m.vertices[6 * i + 2]};
}
glm::vec3 normal(const MeshData& m, std::uint32_t i) {
  return {m.vertices[6 * i + 3], m.vertices[6 * i + 4], m.vertices[6 * i + 5]};
}

// Every non-degenerate triangle winds counter-clockwise seen from outside: its face normal agrees
// with its vertices' normals (which point away from the primitive's centre).
void expect_outward(const MeshData& m, const char* what) {
  ASSERT_EQ(m.indices.size() % 3, 0u) << what;
  int faces = 0;
  for (std::size_t t = 0; t < m.indices.size(); t += 3) {
    const std::uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
    ASSERT_LT(std::max({a, b, c}), m.vertex_count()) << what;
    const glm::vec3 n =
        glm::cross(position(m, b) - position(m, a), position(m, c) - position(m, a));
    if (glm::length(n) < 1e-7f) continue;  // the poles of a sphere
    const glm::vec3 vertex_normals = normal(m, a) + normal(m, b) + normal(m, c);
    EXPECT_GT(glm::dot(n, vertex_normals), 0.0f) << what << " triangle " << t / 3;
    ++faces;
  }
  EXPECT_GT(faces, 0) << what;
  for (std::uint32_t i = 0; i < m.vertex_count(); ++i)
    EXPECT_NEAR(glm::length(normal(m, i)), 1.0f, 1e-5f) << what << " vertex " << i;
}

TEST(Mesh, CubeIsTheUnitCubeWoundOutward) {
  const MeshData m = make_cube();
  EXPECT_EQ(m.vertex_count(), 24u);
  EXPECT_EQ(m.indices.size(), 36u);
  for (std::uint32_t i = 0; i < m.vertex_count(); ++i) {
    const glm::vec3 p = position(m, i);
    EXPECT_FLOAT_EQ(std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}), 1.0f);
    EXPECT_FLOAT_EQ(glm::dot(p, normal(m, i)), 1.0f);  // on the face its normal names
  }
  expect_outward(m, "cube");
}

TEST(Mesh, SphereVerticesAreOnTheUnitSphere) {
  const MeshData m = make_sphere(16, 8);
  EXPECT_EQ(m.vertex_count(), 17u * 9u);
  for (std::uint32_t i = 0; i < m.vertex_count(); ++i)
    EXPECT_NEAR(glm::length(position(m, i)), 1.0f, 1e-6f);
  expect_outward(m, "sphere");
}

TEST(Mesh, HemisphereIsTheUpperHalfOfTheSphere) {
  const MeshData m = make_hemisphere(16, 4);
  EXPECT_EQ(m.vertex_count(), 17u * 5u);
  float lowest = 1.0f;
  for (std::uint32_t i = 0; i < m.vertex_count(); ++i) {
    EXPECT_NEAR(glm::length(position(m, i)), 1.0f, 1e-6f);
    lowest = std::min(lowest, position(m, i).z);
  }
  EXPECT_NEAR(lowest, 0.0f, 1e-6f);  // its rim is the equator, where a capsule's tube ends
  expect_outward(m, "hemisphere");
}

TEST(Mesh, CylinderWithAndWithoutCaps) {
  const MeshData solid = make_cylinder(20, true);
  const MeshData tube = make_cylinder(20, false);
  EXPECT_EQ(tube.indices.size(), 20u * 6u);
  EXPECT_EQ(solid.indices.size(), 20u * 6u + 2u * 20u * 3u);
  for (const MeshData* m : {&solid, &tube})
    for (std::uint32_t i = 0; i < m->vertex_count(); ++i) {
      const glm::vec3 p = position(*m, i);
      EXPECT_LE(std::hypot(p.x, p.y), 1.0f + 1e-6f);
      EXPECT_FLOAT_EQ(std::abs(p.z), 1.0f);
    }
  expect_outward(solid, "cylinder");
  expect_outward(tube, "tube");
}

}  // namespace
}  // namespace marionette::render
