#include "mesh.hpp"

#include <cmath>

namespace marionette::render {
namespace {

constexpr float kTwoPi = 6.28318530717958647692f;
constexpr float kPiF = 3.14159265358979323846f;

void vertex(MeshData& m, float x, float y, float z, float nx, float ny, float nz) {
  m.vertices.insert(m.vertices.end(), {x, y, z, nx, ny, nz});
}

void quad(MeshData& m, std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
  m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
}

}  // namespace

MeshData make_cube() {
  MeshData m;
  // each face: normal n and in-face axes u, v with u x v = n, so (-u-v, +u-v, +u+v, -u+v) is
  // counter-clockwise seen from outside
  const float faces[6][9] = {{1, 0, 0, 0, 1, 0, 0, 0, 1}, {-1, 0, 0, 0, 0, 1, 0, 1, 0},
                             {0, 1, 0, 0, 0, 1, 1, 0, 0}, {0, -1, 0, 1, 0, 0, 0, 0, 1},
                             {0, 0, 1, 1, 0, 0, 0, 1, 0}, {0, 0, -1, 0, 1, 0, 1, 0, 0}};
  for (const auto& f : faces) {
    const auto base = static_cast<std::uint32_t>(m.vertex_count());
    const float su[4] = {-1, 1, 1, -1}, sv[4] = {-1, -1, 1, 1};
    for (int k = 0; k < 4; ++k)
      vertex(m, f[0] + su[k] * f[3] + sv[k] * f[6], f[1] + su[k] * f[4] + sv[k] * f[7],
             f[2] + su[k] * f[5] + sv[k] * f[8], f[0], f[1], f[2]);
    quad(m, base, base + 1, base + 2, base + 3);
  }
  return m;
}

MeshData make_sphere(int slices, int stacks) {
  return make_sphere_zone(slices, stacks, -0.5f * kPiF);
}

MeshData make_hemisphere(int slices, int stacks) {
  return make_sphere_zone(slices, stacks, 0.0f);
}

MeshData make_sphere_zone(int slices, int stacks, float from_latitude) {
  MeshData m;
  const float span = 0.5f * kPiF - from_latitude;
  for (int i = 0; i <= stacks; ++i) {
    const float phi = from_latitude + span * static_cast<float>(i) / static_cast<float>(stacks);
    for (int j = 0; j <= slices; ++j) {
      const float theta = kTwoPi * static_cast<float>(j) / static_cast<float>(slices);
      const float x = std::cos(phi) * std::cos(theta), y = std::cos(phi) * std::sin(theta);
      const float z = std::sin(phi);
      vertex(m, x, y, z, x, y, z);
    }
  }
  // east (growing theta) then north (growing phi) is counter-clockwise from outside
  const auto row = static_cast<std::uint32_t>(slices + 1);
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(stacks); ++i)
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j)
      quad(m, i * row + j, i * row + j + 1, (i + 1) * row + j + 1, (i + 1) * row + j);
  return m;
}

MeshData make_cylinder(int slices, bool caps) {
  MeshData m;
  for (int j = 0; j <= slices; ++j) {
    const float theta = kTwoPi * static_cast<float>(j) / static_cast<float>(slices);
    const float c = std::cos(theta), s = std::sin(theta);
    vertex(m, c, s, -1, c, s, 0);
    vertex(m, c, s, 1, c, s, 0);
  }
  for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j)
    quad(m, 2 * j, 2 * j + 2, 2 * j + 3, 2 * j + 1);
  if (!caps) return m;
  for (const float z : {-1.0f, 1.0f}) {
    const auto center = static_cast<std::uint32_t>(m.vertex_count());
    vertex(m, 0, 0, z, 0, 0, z);
    for (int j = 0; j <= slices; ++j) {
      const float theta = kTwoPi * static_cast<float>(j) / static_cast<float>(slices);
      vertex(m, std::cos(theta), std::sin(theta), z, 0, 0, z);
    }
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j) {
      const std::uint32_t a = center + 1 + j, b = center + 2 + j;
      if (z > 0)
        m.indices.insert(m.indices.end(), {center, a, b});
      else
        m.indices.insert(m.indices.end(), {center, b, a});
    }
  }
  return m;
}

Mesh::Mesh(const MeshData& data) : index_count_(static_cast<GLsizei>(data.indices.size())) {
  GL_CHECK(glGenVertexArrays(1, &vao_));
  GL_CHECK(glGenBuffers(1, &vbo_));
  GL_CHECK(glGenBuffers(1, &ebo_));
  GL_CHECK(glBindVertexArray(vao_));
  GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, vbo_));
  GL_CHECK(glBufferData(GL_ARRAY_BUFFER,
                        static_cast<GLsizeiptr>(data.vertices.size() * sizeof(float)),
                        data.vertices.data(), GL_STATIC_DRAW));
  GL_CHECK(glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo_));
  GL_CHECK(glBufferData(GL_ELEMENT_ARRAY_BUFFER,
                        static_cast<GLsizeiptr>(data.indices.size() * sizeof(std::uint32_t)),
                        data.indices.data(), GL_STATIC_DRAW));
  const GLsizei stride = 6 * sizeof(float);
  GL_CHECK(glEnableVertexAttribArray(0));
  GL_CHECK(glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr));
  GL_CHECK(glEnableVertexAttribArray(1));
  GL_CHECK(glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride,
                                 reinterpret_cast<const void*>(3 * sizeof(float))));
  GL_CHECK(glBindVertexArray(0));
}

Mesh& Mesh::operator=(Mesh&& other) noexcept {
  if (this != &other) {
    release();
    vao_ = other.vao_;
    vbo_ = other.vbo_;
    ebo_ = other.ebo_;
    index_count_ = other.index_count_;
    other.vao_ = other.vbo_ = other.ebo_ = 0;
    other.index_count_ = 0;
  }
  return *this;
}

Mesh::~Mesh() {
  release();
}

void Mesh::release() {
  if (vao_) glDeleteVertexArrays(1, &vao_);
  if (vbo_) glDeleteBuffers(1, &vbo_);
  if (ebo_) glDeleteBuffers(1, &ebo_);
  vao_ = vbo_ = ebo_ = 0;
}

void Mesh::draw() const {
  GL_CHECK(glBindVertexArray(vao_));
  GL_CHECK(glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr));
}

void Mesh::bind() const {
  GL_CHECK(glBindVertexArray(vao_));
}

void Mesh::draw_instanced(GLsizei instances) const {
  GL_CHECK(glBindVertexArray(vao_));
  GL_CHECK(
      glDrawElementsInstanced(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr, instances));
}

}  // namespace marionette::render
