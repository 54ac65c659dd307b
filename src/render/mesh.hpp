// Unit primitives for drawing link shapes: generated on the CPU (testable without GL), then
// uploaded once. Every primitive is centred on its frame's origin, extends to 1 along each axis
// (cylinders along z, z in [-1, 1]), and winds its triangles counter-clockwise seen from outside.
#pragma once

#include <cstdint>
#include <vector>

#include "gl.hpp"

namespace marionette::render {

struct MeshData {
  std::vector<float> vertices;  // x y z nx ny nz per vertex
  std::vector<std::uint32_t> indices;

  std::size_t vertex_count() const { return vertices.size() / 6; }
};

MeshData make_cube();
MeshData make_sphere(int slices, int stacks);
// The half of the unit sphere where z >= 0 (a capsule's end), `stacks` rows from equator to pole.
MeshData make_hemisphere(int slices, int stacks);
// The part of the unit sphere from latitude `from_latitude` (radians, -pi/2 the south pole) to the
// north pole.
MeshData make_sphere_zone(int slices, int stacks, float from_latitude);
// With caps (a solid cylinder) or without (the body of a capsule, whose ends are spheres).
MeshData make_cylinder(int slices, bool caps);

// A mesh on the GPU: vertex array, vertex and index buffers.
class Mesh {
 public:
  Mesh() = default;
  explicit Mesh(const MeshData& data);
  Mesh(Mesh&& other) noexcept { *this = std::move(other); }
  Mesh& operator=(Mesh&& other) noexcept;
  Mesh(const Mesh&) = delete;
  Mesh& operator=(const Mesh&) = delete;
  ~Mesh();

  void draw() const;
  // Binds the vertex array (to point instance attributes into it), then draws it `instances`
  // times.
  void bind() const;
  void draw_instanced(GLsizei instances) const;

 private:
  void release();
  GLuint vao_ = 0, vbo_ = 0, ebo_ = 0;
  GLsizei index_count_ = 0;
};

}  // namespace marionette::render
