// The character pass: the link shapes (instanced meshes, ray-cast spheres, ellipsoids and
// capsules) and the skin (linear blend skinning on the GPU), lit, into the multisampled target.
#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>

#include "renderer_impl.hpp"

namespace marionette::render {
namespace {

// the skin reaches a little beyond the link shapes (fillets at the joints), characteristic lengths
constexpr double kSkinBoundsMargin = 0.03;
// The skin's coarse level is drawn while its grid cells are smaller than this on screen, pixels:
// at the default framing the fine level's triangles are a pixel or two each, and llvmpipe pays
// per triangle (the skinned hand's frame: 55k triangles cost about five times its rigid one's
// drawing). The coarse cells are 8.0 px (hand) and 6.4 px (humanoid) at the default framing at
// 800x600, clear of this; at 12 px its fingers' outlines start to look lumpy.
constexpr double kCoarseCellPixels = 10.0;

}  // namespace

void Renderer::Impl::upload_skin(const Frame& frame) {
  const Scene& scene = frame.scene;
  // the level of detail: the coarse mesh while its cells are small at the character's depth
  const SkinMesh* coarse = scene.skin->coarse.get();
  bool use_coarse = false;
  if (coarse) {
    const OrbitCamera& cam = scene.camera;
    const Vec3 c = posed_bounds(*scene.skeleton, *scene.pose).center();
    const double depth = std::max(dot(c - cam.eye(), cam.forward()), cam.near_clip());
    use_coarse = coarse->cell / world_per_pixel(cam, scene.viewport, depth) < kCoarseCellPixels;
  }
  const SkinMesh& mesh = use_coarse ? *coarse : *scene.skin;
  std::unique_ptr<SkinGpu>& gpu = use_coarse ? skin_gpu_coarse : skin_gpu;
  if (!gpu || gpu->serial() != mesh.serial) gpu = std::make_unique<SkinGpu>(mesh);
  skin_bone_transforms(*scene.skeleton, *scene.pose, bones);
  gpu->set_bones(bones);
  skin_drawn = gpu.get();
}

Aabb Renderer::Impl::character_bounds(const Frame& frame) const {
  Aabb bounds = posed_bounds(*frame.scene.skeleton, *frame.scene.pose);
  if (frame.skinned && !frame.scene.skin->link_bounds.empty()) {
    // a mesh from a file: its links' boxes, posed (upload_skin made the bone transforms)
    bounds.add(posed_skin_bounds(*frame.scene.skin, bones));
  } else if (frame.skinned) {
    bounds.lo -= Vec3(kSkinBoundsMargin * frame.size);
    bounds.hi += Vec3(kSkinBoundsMargin * frame.size);
  }
  return bounds;
}

void Renderer::Impl::draw_character(const Frame& frame) {
  const Scene& scene = frame.scene;
  const OrbitCamera& cam = scene.camera;
  const Vec3 f = cam.forward();
  const bool skinned = frame.skinned, with_shapes = frame.shapes;
  GL_CHECK(glEnable(GL_DEPTH_TEST));
  GL_CHECK(glDepthFunc(GL_LEQUAL));
  GL_CHECK(glEnable(GL_CULL_FACE));
  GL_CHECK(glCullFace(GL_BACK));
  if (with_shapes) shapes->collect(scene, /*lit=*/true, skinned ? scene.skin : nullptr);
  const Program* lit_programs[6] = {skinned ? &skin : nullptr,
                                    with_shapes ? &mesh : nullptr,
                                    with_shapes ? &ellipsoid_quad : nullptr,
                                    with_shapes ? &ellipsoid : nullptr,
                                    with_shapes ? &capsule_quad : nullptr,
                                    with_shapes ? &capsule : nullptr};
  for (const Program* me : lit_programs) {
    if (!me) continue;
    GL_CHECK(glUseProgram(me->id()));
    GL_CHECK(glUniformMatrix4fv(me->uniform("u_view_projection"), 1, GL_FALSE,
                                glm::value_ptr(frame.view_projection_f)));
    const glm::vec3 eye(cam.eye());
    GL_CHECK(glUniform3fv(me->uniform("u_eye"), 1, glm::value_ptr(eye)));
    const Vec3& key = frame.key;
    const Vec3& fill = frame.fill;
    GL_CHECK(glUniform3f(me->uniform("u_key_dir"), float(key.x), float(key.y), float(key.z)));
    GL_CHECK(glUniform3f(me->uniform("u_fill_dir"), float(fill.x), float(fill.y), float(fill.z)));
    if (me == &skin) {
      GL_CHECK(glUniform1i(me->uniform("u_highlight_bone"), scene.highlight_link));
      skin_drawn->draw(1);
    } else if (me == &mesh) {
      shapes->draw(1);
    } else {
      // the boxes' far faces (the rectangles face either way); the edge's coverage becomes
      // the sample mask, alpha then 1
      GL_CHECK(glUniform1f(me->uniform("u_pixel_angle"),
                           float(world_per_pixel(cam, scene.viewport, 1.0))));
      GL_CHECK(glUniform1i(me->uniform("u_samples"), targets.samples));
      GL_CHECK(glCullFace(GL_FRONT));
      if (targets.samples > 0) {
        GL_CHECK(glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE));
        GL_CHECK(glEnable(GL_SAMPLE_ALPHA_TO_ONE));
      }
      using Draw = ShapeBatch::RayCastDraw;
      if (me == &ellipsoid_quad || me == &capsule_quad) {
        const double t = std::tan(0.5 * cam.fov_y);
        const Vec3 ray_right = cam.right() * (t * scene.viewport.aspect());
        const Vec3 ray_up = cam.up() * t;
        // the ray through ndc is f + (ndc - shift) . (ray_right, ray_up): the shifted lens
        // folded into the ray at ndc 0
        const Vec3 ray_zero = f - cam.shift.x * ray_right - cam.shift.y * ray_up;
        GL_CHECK(glUniform3f(me->uniform("u_forward"), float(ray_zero.x), float(ray_zero.y),
                             float(ray_zero.z)));
        GL_CHECK(glUniform3f(me->uniform("u_ray_right"), float(ray_right.x), float(ray_right.y),
                             float(ray_right.z)));
        GL_CHECK(glUniform3f(me->uniform("u_ray_up"), float(ray_up.x), float(ray_up.y),
                             float(ray_up.z)));
        GL_CHECK(glUniform2f(me->uniform("u_viewport"), float(frame.width), float(frame.height)));
        GL_CHECK(glDisable(GL_CULL_FACE));
        shapes->draw_ray_cast(me == &capsule_quad ? Draw::kCapsuleQuads : Draw::kEllipsoidQuads);
        GL_CHECK(glEnable(GL_CULL_FACE));
      } else {
        shapes->draw_ray_cast(me == &capsule ? Draw::kCapsuleBoxes : Draw::kEllipsoidBoxes);
      }
      GL_CHECK(glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE));
      GL_CHECK(glDisable(GL_SAMPLE_ALPHA_TO_ONE));
      GL_CHECK(glCullFace(GL_BACK));
    }
  }
  GL_CHECK(glDisable(GL_CULL_FACE));
}

}  // namespace marionette::render
