#include "shape_batch.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "marionette/motion/skin.hpp"

namespace marionette::render {
namespace {

constexpr GLuint kFirstInstanceLocation = 2;  // a_position and a_normal are 0 and 1

// A matrix as the float columns the vertex shaders read.
void copy_floats(const Mat4& m, float out[16]) {
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[4 * c + r] = float(m[c][r]);
}

float linear_from_srgb(double c) {
  return static_cast<float>(std::pow(std::clamp(c, 0.0, 1.0), 2.2));
}

}  // namespace

ShapeBatch::ShapeBatch() {
  for (std::size_t l = 0; l < kLevelSlices.size(); ++l) {
    const int slices = kLevelSlices[l];
    curved_[kSphere][l] = Mesh(make_sphere(slices, slices / 2));
    curved_[kHemisphere][l] = Mesh(make_hemisphere(slices, std::max(slices / 4, 2)));
    curved_[kCylinder][l] = Mesh(make_cylinder(slices, true));
    curved_[kTube][l] = Mesh(make_cylinder(slices, false));
  }
  cube_ = Mesh(make_cube());
  GL_CHECK(glGenBuffers(1, &buffer_));
  GL_CHECK(glGenBuffers(1, &ray_cast_buffer_));
  GL_CHECK(glGenVertexArrays(1, &splat_vao_));
}

ShapeBatch::~ShapeBatch() {
  if (buffer_) glDeleteBuffers(1, &buffer_);
  if (ray_cast_buffer_) glDeleteBuffers(1, &ray_cast_buffer_);
  if (splat_vao_) glDeleteVertexArrays(1, &splat_vao_);
}

int ShapeBatch::level_for(double radius_pixels) {
  // a polygon of n sides inscribed in a circle of radius r leaves r (1 - cos(pi / n)) between
  // the middle of a side and the circle
  for (std::size_t l = 0; l < kLevelSlices.size(); ++l)
    if (radius_pixels * (1.0 - std::cos(M_PI / kLevelSlices[l])) <= kMaxSilhouetteError)
      return static_cast<int>(l);
  return static_cast<int>(kLevelSlices.size()) - 1;
}

void ShapeBatch::add_ray_cast(const Mat4& world_from_shape, const Vec3& size, bool capsule,
                              const glm::vec4& color, RayCastDraw draw) {
  RayCast rc;
  copy_floats(world_from_shape, rc.world_from_shape);
  for (int k = 0; k < 3; ++k) rc.shape[k] = float(size[k]);
  rc.shape[3] = capsule ? 1.0f : 0.0f;
  for (int k = 0; k < 4; ++k) rc.color[k] = color[k];
  ray_cast_.push_back(rc);
  ray_cast_draw_.push_back(static_cast<unsigned char>(draw));
}

void ShapeBatch::add(int group, const Mat4& world_from_shape, const Vec3& offset, const Vec3& scale,
                     const glm::vec4& color) {
  Instance in;
  Mat4 world_from_mesh = world_from_shape;
  world_from_mesh[3] = world_from_shape * glm::dvec4(offset, 1.0);
  for (int c = 0; c < 3; ++c) world_from_mesh[c] *= scale[c];
  // inverse transpose of R S is R S^-1 for a rotation R and a scale S
  glm::dmat3 n(world_from_shape);
  for (int c = 0; c < 3; ++c) n[c] /= scale[c];
  copy_floats(world_from_mesh, in.world_from_mesh);
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 3; ++r) in.normal_matrix[3 * c + r] = float(n[c][r]);
  for (int k = 0; k < 4; ++k) in.color[k] = color[k];
  by_mesh_[static_cast<std::size_t>(group)].push_back(in);
}

void ShapeBatch::collect(const Scene& scene, bool lit, const SkinMesh* skin) {
  for (auto& list : by_mesh_) list.clear();
  ray_cast_.clear();
  ray_cast_draw_.clear();
  const int levels = static_cast<int>(kLevelSlices.size());
  const int cube_group = kKinds * levels;
  const Skeleton& s = *scene.skeleton;
  const OrbitCamera& cam = scene.camera;
  for (int i = 0; i < s.link_count(); ++i) {
    for (int k = 0; k < static_cast<int>(s.link(i).shapes.size()); ++k) {
      if (skin && !is_rigid_shape(*skin, i, k)) continue;
      const Shape& shape = s.link(i).shapes[static_cast<std::size_t>(k)];
      const Rigid placed = scene.pose->world_from_body[i] * shape.body_from_shape;
      const Mat4 world_from_shape = placed.to_mat4();
      const Vec3& h = shape.half_size;
      int level = 0;
      if (lit) {
        const double depth = dot(placed.translation - cam.eye(), cam.forward());
        const double radius = std::max({h.x, h.y, shape.type == ShapeType::kCapsule ? 0.0 : h.z});
        level = depth <= 0.0 ? levels - 1
                             : level_for(radius / world_per_pixel(cam, scene.viewport, depth));
      }
      const glm::vec4 color(linear_from_srgb(shape.color.r), linear_from_srgb(shape.color.g),
                            linear_from_srgb(shape.color.b),
                            i == scene.highlight_link ? 1.0f : 0.0f);
      const int at = level;
      if (lit && (shape.type == ShapeType::kSphere || shape.type == ShapeType::kEllipsoid ||
                  shape.type == ShapeType::kCapsule)) {
        const bool capsule = shape.type == ShapeType::kCapsule;
        // a rectangle needs the whole shape in front of the eye (with room to spare)
        const double reach = capsule ? h.z + h.x : std::max({h.x, h.y, h.z});
        const double depth = dot(placed.translation - cam.eye(), cam.forward());
        const bool quad = depth - reach > kQuadNearClips * cam.near_clip();
        const RayCastDraw draw =
            capsule ? (quad ? RayCastDraw::kCapsuleQuads : RayCastDraw::kCapsuleBoxes)
                    : (quad ? RayCastDraw::kEllipsoidQuads : RayCastDraw::kEllipsoidBoxes);
        add_ray_cast(world_from_shape, capsule ? Vec3(h.x, h.x, h.z) : h, capsule, color, draw);
        continue;
      }
      if (!lit && (shape.type == ShapeType::kSphere || shape.type == ShapeType::kCapsule)) {
        // a shadow splat: a sphere is a capsule of no length
        const double length = shape.type == ShapeType::kCapsule ? h.z : 0.0;
        add_ray_cast(world_from_shape, Vec3(h.x, h.x, length), true, color,
                     RayCastDraw::kCapsuleBoxes);
        continue;
      }
      switch (shape.type) {
        case ShapeType::kBox:
          add(cube_group, world_from_shape, Vec3(0.0), h, color);
          break;
        case ShapeType::kSphere:
        case ShapeType::kEllipsoid:
          add(kSphere * levels + at, world_from_shape, Vec3(0.0), h, color);
          break;
        case ShapeType::kCylinder:
          add(kCylinder * levels + at, world_from_shape, Vec3(0.0), h, color);
          break;
        case ShapeType::kCapsule: {
          if (h.z > 0.0) add(kTube * levels + at, world_from_shape, Vec3(0.0), h, color);
          add(kHemisphere * levels + at, world_from_shape, {0, 0, h.z}, Vec3(h.x), color);
          // the other end: the shape frame turned half a turn about its x axis
          Mat4 turned = world_from_shape;
          turned[1] = -turned[1];
          turned[2] = -turned[2];
          add(kHemisphere * levels + at, turned, {0, 0, h.z}, Vec3(h.x), color);
          break;
        }
      }
    }
  }
  // the ray-cast shapes in the order of RayCastDraw (each kind keeps its order)
  ray_cast_starts_.fill(0);
  for (unsigned char d : ray_cast_draw_) ++ray_cast_starts_[d + 1u];
  for (std::size_t k = 1; k < ray_cast_starts_.size(); ++k)
    ray_cast_starts_[k] += ray_cast_starts_[k - 1];
  {
    std::array<std::size_t, 4> at{};
    std::copy_n(ray_cast_starts_.begin(), at.size(), at.begin());
    sorted_.resize(ray_cast_.size());
    for (std::size_t k = 0; k < ray_cast_.size(); ++k)
      sorted_[at[ray_cast_draw_[k]]++] = ray_cast_[k];
    ray_cast_.swap(sorted_);
  }
  // one buffer, the instances of each mesh together
  packed_.clear();
  groups_.clear();
  for (int g = 0; g < static_cast<int>(by_mesh_.size()); ++g) {
    const std::vector<Instance>& list = by_mesh_[static_cast<std::size_t>(g)];
    if (list.empty()) continue;
    const Mesh* mesh =
        g == cube_group
            ? &cube_
            : &curved_[static_cast<std::size_t>(g / levels)][static_cast<std::size_t>(g % levels)];
    groups_.push_back(
        {mesh, static_cast<GLsizei>(packed_.size()), static_cast<GLsizei>(list.size())});
    packed_.insert(packed_.end(), list.begin(), list.end());
  }
  GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, buffer_));
  GL_CHECK(glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(packed_.size() * sizeof(Instance)),
                        packed_.data(), GL_STREAM_DRAW));
  GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, ray_cast_buffer_));
  GL_CHECK(glBufferData(GL_ARRAY_BUFFER,
                        static_cast<GLsizeiptr>(ray_cast_.size() * sizeof(RayCast)),
                        ray_cast_.data(), GL_STREAM_DRAW));
  GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, 0));
}

void ShapeBatch::draw_ray_cast(RayCastDraw which) const {
  const auto k = static_cast<std::size_t>(which);
  const std::size_t first = ray_cast_starts_[k], count = ray_cast_starts_[k + 1] - first;
  if (count == 0) return;
  if (which == RayCastDraw::kEllipsoidQuads || which == RayCastDraw::kCapsuleQuads) {
    GL_CHECK(glBindVertexArray(splat_vao_));
    point_ray_cast_attributes(first, 1);
    GL_CHECK(glDrawArraysInstanced(GL_TRIANGLES, 0, 6, static_cast<GLsizei>(count)));
  } else {
    cube_.bind();
    point_ray_cast_attributes(first, 1);
    cube_.draw_instanced(static_cast<GLsizei>(count));
  }
  GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, 0));
  GL_CHECK(glBindVertexArray(0));
}

void ShapeBatch::draw_splats(int repeat) const {
  if (ray_cast_.empty()) return;
  GL_CHECK(glBindVertexArray(splat_vao_));
  point_ray_cast_attributes(0, repeat);
  GL_CHECK(
      glDrawArraysInstanced(GL_TRIANGLES, 0, 6, static_cast<GLsizei>(ray_cast_.size()) * repeat));
  GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, 0));
  GL_CHECK(glBindVertexArray(0));
}

void ShapeBatch::point_ray_cast_attributes(std::size_t first, int repeat) const {
  const GLsizei stride = sizeof(RayCast);
  GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, ray_cast_buffer_));
  // the matrix's four columns, the shape, the colour
  for (GLuint k = 0; k < 6; ++k) {
    const GLuint location = kFirstInstanceLocation + k;
    const std::size_t at = first * sizeof(RayCast) +
                           (k < 4    ? offsetof(RayCast, world_from_shape) + 4 * k * sizeof(float)
                            : k == 4 ? offsetof(RayCast, shape)
                                     : offsetof(RayCast, color));
    GL_CHECK(glEnableVertexAttribArray(location));
    GL_CHECK(glVertexAttribPointer(location, 4, GL_FLOAT, GL_FALSE, stride,
                                   reinterpret_cast<const void*>(at)));
    GL_CHECK(glVertexAttribDivisor(location, static_cast<GLuint>(repeat)));
  }
  // the mesh attributes' locations past these would be left pointing into this buffer
  for (GLuint location = kFirstInstanceLocation + 6; location < kFirstInstanceLocation + 8;
       ++location)
    GL_CHECK(glDisableVertexAttribArray(location));
}

void ShapeBatch::draw(int repeat) const {
  const GLsizei stride = sizeof(Instance);
  // the columns of the two matrices, then the colour
  struct Column {
    GLint size;
    std::size_t offset;
  };
  const Column columns[] = {{4, offsetof(Instance, world_from_mesh)},
                            {4, offsetof(Instance, world_from_mesh) + 4 * sizeof(float)},
                            {4, offsetof(Instance, world_from_mesh) + 8 * sizeof(float)},
                            {4, offsetof(Instance, world_from_mesh) + 12 * sizeof(float)},
                            {3, offsetof(Instance, normal_matrix)},
                            {3, offsetof(Instance, normal_matrix) + 3 * sizeof(float)},
                            {3, offsetof(Instance, normal_matrix) + 6 * sizeof(float)},
                            {4, offsetof(Instance, color)}};
  for (const Group& g : groups_) {
    g.mesh->bind();
    GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, buffer_));
    GLuint location = kFirstInstanceLocation;
    for (const Column& c : columns) {
      const std::size_t at = static_cast<std::size_t>(g.first) * stride + c.offset;
      GL_CHECK(glEnableVertexAttribArray(location));
      GL_CHECK(glVertexAttribPointer(location, c.size, GL_FLOAT, GL_FALSE, stride,
                                     reinterpret_cast<const void*>(at)));
      GL_CHECK(glVertexAttribDivisor(location, static_cast<GLuint>(repeat)));
      ++location;
    }
    g.mesh->draw_instanced(g.count * repeat);
  }
  GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, 0));
  GL_CHECK(glBindVertexArray(0));
}

}  // namespace marionette::render
