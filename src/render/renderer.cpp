// The renderer's entry points: create() builds the programs and GL objects of every pass, draw()
// runs the passes of a frame in order (environment, shadows, character, overlay, composite; each
// in its own *_pass.cpp file, sharing Renderer::Impl from renderer_impl.hpp).
#include "marionette/render/renderer.hpp"

#include <algorithm>

#include "renderer_impl.hpp"

namespace marionette::render {
namespace {

// The values every pass of a frame reads, worked out once.
Frame frame_of(const Scene& scene, unsigned target_framebuffer, int w, int h) {
  const bool posed = scene.skeleton && scene.pose;
  const bool skinned = posed && scene.skin;
  const OrbitCamera& cam = scene.camera;
  const glm::dmat4 vp = projection_matrix(cam, scene.viewport) * view_matrix(cam);
  // lights follow the camera: the key from above, behind and left of the viewer, the fill from
  // the right; the shadow's light is the key's, steepened (its xy offset per metre of height)
  const Vec3 f = cam.forward(), right = cam.right(), up(0, 0, 1);
  const Vec3 key = glm::normalize(-0.5 * right - 0.6 * f + 0.9 * up);
  const Vec3 fill = glm::normalize(0.85 * right - 0.3 * f - 0.2 * up);
  return Frame{
      .scene = scene,
      .target_framebuffer = target_framebuffer,
      .width = w,
      .height = h,
      .posed = posed,
      .skinned = skinned,
      .shapes = !skinned || !scene.skin->rigid_shapes.empty(),
      .view_projection = vp,
      .view_projection_f = to_float(vp),
      .key = key,
      .fill = fill,
      .shadow_slope = Vec3(0.35 * key.x, 0.35 * key.y, 0.0),
      .size = posed ? scene.skeleton->characteristic_length() : 1.0,
      .root = posed ? scene.skeleton->center(0) : Vec3(0.0),
      .cover = {std::clamp(scene.covered.x0, 0, w), std::clamp(scene.covered.y0, 0, h),
                std::clamp(scene.covered.x1, 0, w), std::clamp(scene.covered.y1, 0, h)},
  };
}

// The GL state every pass starts from.
void reset_state() {
  GL_CHECK(glDisable(GL_SCISSOR_TEST));
  GL_CHECK(glDisable(GL_STENCIL_TEST));
  GL_CHECK(glDisable(GL_CULL_FACE));
  GL_CHECK(glDisable(GL_BLEND));
  GL_CHECK(glDisable(GL_DEPTH_TEST));
  GL_CHECK(glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE));
  GL_CHECK(glDepthMask(GL_TRUE));
}

// Leaves the target bound and the state plain, for Dear ImGui and glReadPixels.
void leave_plain_state(unsigned target_framebuffer, int w, int h) {
  GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, target_framebuffer));
  GL_CHECK(glViewport(0, 0, w, h));
  GL_CHECK(glBindVertexArray(0));
  GL_CHECK(glUseProgram(0));
  GL_CHECK(glDisable(GL_DEPTH_TEST));
  GL_CHECK(glDisable(GL_BLEND));
  GL_CHECK(glDisable(GL_SCISSOR_TEST));
}

}  // namespace

Renderer::Impl::~Impl() {
  skin_gpu.reset();
  skin_gpu_coarse.reset();
  shapes.reset();
  targets.release();
  if (empty_vao) glDeleteVertexArrays(1, &empty_vao);
  if (overlay_vao) glDeleteVertexArrays(1, &overlay_vao);
  if (overlay_vbo) glDeleteBuffers(1, &overlay_vbo);
  if (composite_vao) glDeleteVertexArrays(1, &composite_vao);
  if (composite_vbo) glDeleteBuffers(1, &composite_vbo);
  if (shadow_fbo) glDeleteFramebuffers(1, &shadow_fbo);
  if (shadow_map) glDeleteTextures(1, &shadow_map);
}

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

int Renderer::samples() const {
  return impl_->targets.samples;
}

Result<std::unique_ptr<Renderer>> Renderer::create() {
  auto impl = std::make_unique<Impl>();
  struct Build {
    Program* program;
    const char* vertex;
    const char* fragment;
  };
  for (const Build& b :
       {Build{&impl->mesh, "mesh.vert", "mesh.frag"},
        Build{&impl->capsule, "impostor.vert", "capsule.frag"},
        Build{&impl->ellipsoid, "impostor.vert", "ellipsoid.frag"},
        Build{&impl->ellipsoid_quad, "impostor_quad.vert", "ellipsoid.frag"},
        Build{&impl->capsule_quad, "impostor_quad.vert", "capsule.frag"},
        Build{&impl->background, "background.vert", "background.frag"},
        Build{&impl->floor, "floor.vert", "floor.frag"},
        Build{&impl->floor_shadow, "floor_shadow.vert", "floor_shadow.frag"},
        Build{&impl->floor_shadow_fade, "floor_shadow.vert", "floor_shadow_fade.frag"},
        Build{&impl->shadow, "shadow.vert", "shadow.frag"},
        Build{&impl->shadow_splat, "shadow_splat.vert", "shadow_splat.frag"},
        Build{&impl->overlay, "overlay.vert", "overlay.frag"},
        Build{&impl->composite, "composite.vert", "composite.frag"},
        Build{&impl->composite_single, "composite.vert", "composite_single.frag"},
        Build{&impl->copy, "background.vert", "copy.frag"},
        Build{&impl->skin, "skin.vert", "skin.frag"},
        Build{&impl->skin_shadow, "skin_shadow.vert", "shadow.frag"}}) {
    Result<Program> p = Program::build(b.vertex, b.fragment);
    if (!p) return make_error(p.error());
    *b.program = std::move(p).value();
  }
  SkinGpu::bind_bones_block(impl->skin);
  SkinGpu::bind_bones_block(impl->skin_shadow);
  impl->shapes = std::make_unique<ShapeBatch>();
  MeshData quad;
  quad.vertices = {-1, -1, 0, 0, 0, 1, 1, -1, 0, 0, 0, 1, 1, 1, 0, 0, 0, 1, -1, 1, 0, 0, 0, 1};
  quad.indices = {0, 1, 2, 0, 2, 3};
  impl->floor_quad = Mesh(quad);

  GL_CHECK(glGenVertexArrays(1, &impl->empty_vao));
  impl->create_overlay_buffers();
  impl->create_composite_buffers();
  GL_CHECK(glGetIntegerv(GL_MAX_SAMPLES, &impl->targets.max_samples));
  if (!impl->create_shadow_map())
    return make_error("OpenGL: the shadow map framebuffer is incomplete");
  return std::unique_ptr<Renderer>(new Renderer(std::move(impl)));
}

// A frame: the environment (background, floor) from its cache or drawn anew, the character's
// shadow map, then the character and its markers, multisampled, in the screen rectangle they
// cover; last, one pass over the target composes the three (resolving the samples as it reads
// them). Full-screen passes are what a software rasteriser pays for (with MSAA several times
// over), so only the small rectangle around the character is multisampled, the large floor is
// drawn again only when the camera moves, and the target is written once.
void Renderer::draw(const Scene& scene, unsigned target_framebuffer) {
  Impl& r = *impl_;
  const int w = std::max(scene.viewport.width, 1), h = std::max(scene.viewport.height, 1);
  if (!r.targets.ensure_environment(w, h)) return;
  const Frame frame = frame_of(scene, target_framebuffer, w, h);
  reset_state();

  // environment: the background gradient and the floor grid, drawn only when the view changed
  r.draw_environment(frame);
  // the skin, uploaded when it is a new one, and its bones for this pose
  if (frame.skinned) r.upload_skin(frame);

  ScreenRect rect;  // where the character was drawn (GL's bottom-up pixels); empty: nowhere
  if (frame.posed) {
    // shadows: the shadow map, then the environment copied to the target with the shadows
    // multiplied onto its floor; done as soon as the map is, so the rasteriser's threads fill
    // the target while the character is set up
    const Aabb bounds = r.character_bounds(frame);
    const FloorShadow floor_shadow = r.draw_shadow_map(frame, bounds);
    r.copy_environment(frame);
    r.draw_floor_shadows(frame, floor_shadow);

    // the rectangle the character and its markers cover, and its multisampled target
    r.build_overlay(frame);
    const ScreenRect area = r.character_rect(frame, bounds);
    if (!area.empty() && r.targets.ensure_character(area.x1 - area.x0, area.y1 - area.y0)) {
      r.targets.bind_character(area, w, h);
      // character: the shapes and the skin, lit; overlay: the markers over them
      r.draw_character(frame);
      r.draw_overlay(frame);
      GL_CHECK(glDisable(GL_SCISSOR_TEST));
      r.build_composite_quads(frame, area);
      rect = area;
    }
  } else {
    // no character: the environment alone
    r.copy_environment(frame);
  }

  // composite: the character's samples resolved and blended over the target, in its tiles
  r.draw_composite(frame, rect);
  leave_plain_state(target_framebuffer, w, h);
}

}  // namespace marionette::render
