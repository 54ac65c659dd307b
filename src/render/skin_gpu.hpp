// The skin on the GPU: the rest mesh with its bone indices and weights in a vertex array, the
// bone transforms T_b in a uniform block (shaders/skin.vert), and, for tests, the vertex shader's
// output read back by transform feedback.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "gl.hpp"
#include "marionette/motion/skin.hpp"
#include "marionette/numerics/result.hpp"
#include "shader.hpp"

namespace marionette::render {

class SkinGpu {
 public:
  // The uniform block binding point of the bone matrices.
  static constexpr GLuint kBonesBinding = 1;

  // Uploads the mesh (a current context is needed, as for every GL object).
  explicit SkinGpu(const SkinMesh& mesh);
  ~SkinGpu();
  SkinGpu(const SkinGpu&) = delete;
  SkinGpu& operator=(const SkinGpu&) = delete;

  // The SkinMesh::serial of the mesh uploaded.
  std::uint64_t serial() const { return serial_; }
  // Sends T_b for every link (as floats) into the bone block.
  void set_bones(std::span<const Rigid> bones);
  // Binds the bone block and draws the triangles `instances` times with whatever skinning program
  // is bound.
  void draw(int instances) const;
  // Binds the bone block and draws every vertex once as a point (for transform feedback).
  void draw_points() const;

  // Tells a program that declares the Bones block where to find it.
  static void bind_bones_block(const Program& program);

 private:
  GLuint vao_ = 0, vbo_ = 0, ebo_ = 0, ubo_ = 0;
  GLsizei index_count_ = 0, vertex_count_ = 0;
  std::uint64_t serial_ = 0;
};

// Runs shaders/skin.vert on every vertex of `mesh` with the bones `bones` and reads its world
// positions and normals back by transform feedback: x y z nx ny nz per vertex, in vertex order.
// Needs a current context.
Result<std::vector<float>> skin_on_gpu(const SkinMesh& mesh, std::span<const Rigid> bones);

}  // namespace marionette::render
