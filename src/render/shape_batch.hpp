// The link shapes as instanced draws: every shape becomes one instance (its placement, normal
// matrix and colour) of a unit primitive mesh, and each mesh is drawn once for all its instances.
//
// A software rasteriser pays for every draw call (state validation, vertex setup) and above all
// for every triangle (several times over with MSAA), so:
// - a character of 60 capsules drawn shape by shape, five times a frame (four shadow directions
//   and the lit pass), spent more on calls than on pixels; grouped, a frame makes one draw per
//   mesh in use;
// - lit spheres, ellipsoids and capsules are ray cast (shaders/impostor.frag) in a box of 12
//   triangles each, exact at any size, instead of meshes of hundreds;
// - the meshes (boxes, cylinders, and every shape's shadow) get levels of detail: the fewest
//   slices whose silhouette stays within half a pixel of the true curve at the shape's size on
//   screen, and the coarsest for shadows (flattened and blurred). A capsule's mesh is its tube and
//   two hemispheres (whole spheres at its ends drew their inner halves for nothing);
// - in the shadow map, a sphere or capsule is a splat: the flattened shape is (to within the
//   light's small slant) a disc or a stadium, drawn as one quad.
#pragma once

#include <array>
#include <vector>

#include "gl.hpp"
#include "marionette/render/renderer.hpp"
#include "mesh.hpp"

namespace marionette::render {

class ShapeBatch {
 public:
  // Slices around the axis of the sphere, cylinder and tube meshes, coarsest first.
  static constexpr std::array<int, 6> kLevelSlices = {8, 12, 16, 24, 32, 40};
  // The silhouette's greatest distance from the true curve a level may leave, pixels.
  static constexpr double kMaxSilhouetteError = 0.5;

  // Needs a current context: builds the meshes and the instance buffer.
  ShapeBatch();
  ~ShapeBatch();
  ShapeBatch(const ShapeBatch&) = delete;
  ShapeBatch& operator=(const ShapeBatch&) = delete;

  // Collects the scene's shapes (only the skin's rigid ones if `skin`), replacing what was
  // collected before: lit, with colours, highlight and a level of detail each, the curved ones
  // (spheres, ellipsoids, capsules) for ray casting; else (shadows) spheres and capsules as
  // splats and the others as coarse meshes.
  void collect(const Scene& scene, bool lit, const SkinMesh* skin);
  // Draws the collected meshes with the bound program (shaders/mesh.vert's attributes), each
  // instance `repeat` times in a row (gl_InstanceID / repeat is the shape, gl_InstanceID % repeat
  // the repetition).
  void draw(int repeat) const;
  // The lit ray-cast shapes, by how they are drawn.
  // Shapes wholly in front of the eye are drawn in a screen rectangle, the others in a box.
  enum class RayCastDraw {
    kEllipsoidQuads,  // spheres and ellipsoids
    kEllipsoidBoxes,
    kCapsuleQuads,
    kCapsuleBoxes,
  };
  // Draws the collected ray-cast shapes of one kind with the bound program (the boxes:
  // shaders/impostor.vert's attributes; the rectangles: shaders/impostor_quad.vert's).
  void draw_ray_cast(RayCastDraw which) const;
  // Shadows: draws the collected spheres' and capsules' splats (a quad each, shadow_splat.vert's
  // attributes), each `repeat` times in a row.
  void draw_splats(int repeat) const;

  // A ray-cast shape is drawn in a screen rectangle when its nearest point is at least this many
  // near-clip distances in front of the eye (else in a box).
  static constexpr double kQuadNearClips = 2.0;
  // The level (index into kLevelSlices) for a curved shape of `radius_pixels` on screen.
  static int level_for(double radius_pixels);

 private:
  // Per instance, as the vertex shaders read it (attribute locations 2 to 9).
  struct Instance {
    float world_from_mesh[16];
    float normal_matrix[9];
    float color[4];  // linear RGB, highlight
  };
  // Per ray-cast shape, as shaders/impostor.vert reads it (locations 2 to 7).
  struct RayCast {
    float world_from_shape[16];
    float shape[4];  // ellipsoid: semi-axes, 0; capsule: radius, radius, half length, 1
    float color[4];
  };
  enum Kind { kSphere = 0, kHemisphere = 1, kCylinder = 2, kTube = 3, kKinds = 4 };
  struct Group {
    const Mesh* mesh = nullptr;
    GLsizei first = 0, count = 0;  // instances in packed_
  };

  void point_ray_cast_attributes(std::size_t first, int repeat) const;
  // size: an ellipsoid's semi-axes, or a capsule's radius, radius, half length
  void add_ray_cast(const Mat4& world_from_shape, const Vec3& size, bool capsule,
                    const glm::vec4& color, RayCastDraw draw);
  void add(int group, const Mat4& world_from_shape, const Vec3& offset, const Vec3& scale,
           const glm::vec4& color);

  std::array<std::array<Mesh, kLevelSlices.size()>, kKinds> curved_;
  Mesh cube_;
  // instances by mesh while collecting (cube last), then packed in that order
  std::array<std::vector<Instance>, kKinds * kLevelSlices.size() + 1> by_mesh_;
  std::vector<Instance> packed_;
  std::vector<Group> groups_;
  // lit: in the order of RayCastDraw; shadows: the spheres and capsules
  std::vector<RayCast> ray_cast_;
  std::vector<unsigned char> ray_cast_draw_;      // each one's RayCastDraw, while collecting
  std::vector<RayCast> sorted_;                   // ray_cast_ sorted by it (swapped in)
  std::array<std::size_t, 5> ray_cast_starts_{};  // where each RayCastDraw starts, and the end
  GLuint buffer_ = 0, ray_cast_buffer_ = 0;
  GLuint splat_vao_ = 0;  // no vertex attributes: a splat's corners come from gl_VertexID
};

}  // namespace marionette::render
