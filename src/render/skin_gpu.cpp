#include "skin_gpu.hpp"

#include <cstddef>
#include <glm/gtc/type_ptr.hpp>

namespace marionette::render {
namespace {

// One vertex as skin.vert reads it.
struct GpuVertex {
  float position[3];
  float normal[3];
  float color[3];
  std::uint8_t bones[kSkinInfluences];
  float weights[kSkinInfluences];
};

}  // namespace

SkinGpu::SkinGpu(const SkinMesh& mesh)
    : index_count_(static_cast<GLsizei>(mesh.indices.size())),
      vertex_count_(static_cast<GLsizei>(mesh.vertex_count())),
      serial_(mesh.serial) {
  std::vector<GpuVertex> vertices(mesh.vertex_count());
  for (std::size_t v = 0; v < vertices.size(); ++v) {
    GpuVertex& g = vertices[v];
    for (int c = 0; c < 3; ++c) {
      g.position[c] = static_cast<float>(mesh.positions[v][c]);
      g.normal[c] = static_cast<float>(mesh.normals[v][c]);
      g.color[c] = static_cast<float>(mesh.colors[v][c]);
    }
    for (int k = 0; k < kSkinInfluences; ++k) {
      g.bones[k] = static_cast<std::uint8_t>(mesh.bones[v][static_cast<std::size_t>(k)]);
      g.weights[k] = static_cast<float>(mesh.weights[v][static_cast<std::size_t>(k)]);
    }
  }
  static_assert(kMaxSkinBones <= 256, "bone indices are sent as bytes");
  GL_CHECK(glGenVertexArrays(1, &vao_));
  GL_CHECK(glGenBuffers(1, &vbo_));
  GL_CHECK(glGenBuffers(1, &ebo_));
  GL_CHECK(glGenBuffers(1, &ubo_));
  GL_CHECK(glBindVertexArray(vao_));
  GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, vbo_));
  GL_CHECK(glBufferData(GL_ARRAY_BUFFER,
                        static_cast<GLsizeiptr>(vertices.size() * sizeof(GpuVertex)),
                        vertices.data(), GL_STATIC_DRAW));
  GL_CHECK(glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_));
  GL_CHECK(glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                        static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                        mesh.indices.data(), GL_STATIC_DRAW));
  const GLsizei stride = sizeof(GpuVertex);
  auto offset = [](std::size_t bytes) { return reinterpret_cast<const void*>(bytes); };
  GL_CHECK(glEnableVertexAttribArray(0));
  GL_CHECK(glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride,
                                 offset(offsetof(GpuVertex, position))));
  GL_CHECK(glEnableVertexAttribArray(1));
  GL_CHECK(
      glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, offset(offsetof(GpuVertex, normal))));
  GL_CHECK(glEnableVertexAttribArray(2));
  GL_CHECK(
      glVertexAttribPointer(2, 3, GL_FLOAT, GL_FALSE, stride, offset(offsetof(GpuVertex, color))));
  GL_CHECK(glEnableVertexAttribArray(3));
  GL_CHECK(glVertexAttribIPointer(3, kSkinInfluences, GL_UNSIGNED_BYTE, stride,
                                  offset(offsetof(GpuVertex, bones))));
  GL_CHECK(glEnableVertexAttribArray(4));
  GL_CHECK(glVertexAttribPointer(4, kSkinInfluences, GL_FLOAT, GL_FALSE, stride,
                                 offset(offsetof(GpuVertex, weights))));
  GL_CHECK(glBindVertexArray(0));
  GL_CHECK(glBindBuffer(GL_UNIFORM_BUFFER, ubo_));
  GL_CHECK(
      glBufferData(GL_UNIFORM_BUFFER, kMaxSkinBones * sizeof(glm::mat4), nullptr, GL_DYNAMIC_DRAW));
  GL_CHECK(glBindBuffer(GL_UNIFORM_BUFFER, 0));
}

SkinGpu::~SkinGpu() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
  const GLuint buffers[3] = {vbo_, ebo_, ubo_};
  for (GLuint b : buffers)
    if (b) glDeleteBuffers(1, &b);
}

void SkinGpu::set_bones(std::span<const Rigid> bones) {
  std::vector<glm::mat4> m(std::min<std::size_t>(bones.size(), kMaxSkinBones));
  for (std::size_t b = 0; b < m.size(); ++b) m[b] = glm::mat4(bones[b].to_mat4());
  GL_CHECK(glBindBuffer(GL_UNIFORM_BUFFER, ubo_));
  GL_CHECK(glBufferSubData(GL_UNIFORM_BUFFER, 0,
                           static_cast<GLsizeiptr>(m.size() * sizeof(glm::mat4)), m.data()));
  GL_CHECK(glBindBuffer(GL_UNIFORM_BUFFER, 0));
}

void SkinGpu::draw(int instances) const {
  GL_CHECK(glBindBufferBase(GL_UNIFORM_BUFFER, kBonesBinding, ubo_));
  GL_CHECK(glBindVertexArray(vao_));
  GL_CHECK(
      glDrawElementsInstanced(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr, instances));
  GL_CHECK(glBindVertexArray(0));
}

void SkinGpu::draw_points() const {
  GL_CHECK(glBindBufferBase(GL_UNIFORM_BUFFER, kBonesBinding, ubo_));
  GL_CHECK(glBindVertexArray(vao_));
  GL_CHECK(glDrawArrays(GL_POINTS, 0, vertex_count_));
  GL_CHECK(glBindVertexArray(0));
}

void SkinGpu::bind_bones_block(const Program& program) {
  const GLuint block = glGetUniformBlockIndex(program.id(), "Bones");
  if (block != GL_INVALID_INDEX)
    GL_CHECK(glUniformBlockBinding(program.id(), block, kBonesBinding));
}

Result<std::vector<float>> skin_on_gpu(const SkinMesh& mesh, std::span<const Rigid> bones) {
  static const char* const kCaptured[] = {"v_world", "v_normal"};
  Result<Program> program = Program::build("skin.vert", "skin.frag", kCaptured);
  if (!program) return make_error(program.error());
  SkinGpu::bind_bones_block(*program);
  SkinGpu gpu(mesh);
  gpu.set_bones(bones);
  const std::size_t floats = 6 * mesh.vertex_count();
  GLuint feedback = 0;
  GL_CHECK(glGenBuffers(1, &feedback));
  GL_CHECK(glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, feedback));
  GL_CHECK(glBufferData(GL_TRANSFORM_FEEDBACK_BUFFER,
                        static_cast<GLsizeiptr>(floats * sizeof(float)), nullptr, GL_STREAM_READ));
  GL_CHECK(glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, feedback));
  GL_CHECK(glUseProgram(program->id()));
  GL_CHECK(glUniformMatrix4fv(glGetUniformLocation(program->id(), "u_view_projection"), 1, GL_FALSE,
                              glm::value_ptr(glm::mat4(1.0f))));
  GL_CHECK(glUniform1i(glGetUniformLocation(program->id(), "u_highlight_bone"), -1));
  GL_CHECK(glEnable(GL_RASTERIZER_DISCARD));
  GL_CHECK(glBeginTransformFeedback(GL_POINTS));
  gpu.draw_points();
  GL_CHECK(glEndTransformFeedback());
  GL_CHECK(glDisable(GL_RASTERIZER_DISCARD));
  GL_CHECK(glFinish());
  std::vector<float> out(floats);
  GL_CHECK(glGetBufferSubData(GL_TRANSFORM_FEEDBACK_BUFFER, 0,
                              static_cast<GLsizeiptr>(floats * sizeof(float)), out.data()));
  GL_CHECK(glBindBufferBase(GL_TRANSFORM_FEEDBACK_BUFFER, 0, 0));
  GL_CHECK(glBindBuffer(GL_TRANSFORM_FEEDBACK_BUFFER, 0));
  GL_CHECK(glDeleteBuffers(1, &feedback));
  GL_CHECK(glUseProgram(0));
  return out;
}

}  // namespace marionette::render
