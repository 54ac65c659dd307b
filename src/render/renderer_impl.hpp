// The renderer's private state (Renderer::Impl) and what its passes share: the per-frame values
// (Frame), the floor's shadows, the overlay's vertices. One pass per file: environment_pass.cpp
// (background, floor), shadow_pass.cpp (shadow map, floor shadows), character_pass.cpp (shapes,
// skin), overlay_pass.cpp (joint, pin, centre-of-mass and support markers), composite_pass.cpp
// (the character's samples resolved into the target); render_targets.cpp holds the framebuffers.
#pragma once

#include <memory>
#include <vector>

#include <glm/mat4x4.hpp>

#include "gl.hpp"
#include "marionette/render/renderer.hpp"
#include "mesh.hpp"
#include "render_targets.hpp"
#include "shader.hpp"
#include "shape_batch.hpp"
#include "skin_gpu.hpp"

namespace marionette::render {

// the floor extends this many characteristic lengths from the root, and fades out from this
// fraction of that on (the environment draws it, the floor shadows stop where it fades)
constexpr double kFloorHalfSize = 3.0;
constexpr float kFloorFadeFrom = 0.55f;

// A matrix in the GPU's single precision.
inline glm::mat4 to_float(const Mat4& m) {
  return glm::mat4(m);
}

// What every pass of a frame reads: the scene and what is worked out from it once per frame.
struct Frame {
  const Scene& scene;
  unsigned target_framebuffer;
  int width, height;  // the viewport's, at least 1
  bool posed;         // a skeleton and a pose to draw
  bool skinned;       // the skin drawn (posed with a skin)
  bool shapes;        // link shapes drawn: all of them, or the skin's rigid ones
  glm::dmat4 view_projection;
  glm::mat4 view_projection_f;  // the same, for the GPU
  Vec3 key, fill;               // the lights' directions (see frame_of in renderer.cpp)
  Vec3 shadow_slope;            // the shadow's light: xy offset per metre of height
  double size;                  // the character's characteristic length, 1 without one
  Vec3 root;                    // the root's centre, 0 without a character
  ScreenRect cover;             // scene.covered within the viewport
};

// Draws with `draw_call` where the viewport is not covered (frame.cover): in up to four
// scissored rectangles around the cover, or everywhere when nothing covers it (for the
// full-screen passes; the composite leaves out the covered tiles instead).
template <class DrawCall>
void draw_outside_cover(const Frame& frame, DrawCall&& draw_call) {
  const ScreenRect& cover = frame.cover;
  if (cover.empty()) {
    draw_call();
    return;
  }
  const int w = frame.width, h = frame.height;
  const ScreenRect parts[4] = {{0, 0, w, cover.y0},
                               {0, cover.y1, w, h},
                               {0, cover.y0, cover.x0, cover.y1},
                               {cover.x1, cover.y0, w, cover.y1}};
  GL_CHECK(glEnable(GL_SCISSOR_TEST));
  for (const ScreenRect& p : parts) {
    if (p.empty()) continue;
    GL_CHECK(glScissor(p.x0, p.y0, p.x1 - p.x0, p.y1 - p.y0));
    draw_call();
  }
  GL_CHECK(glDisable(GL_SCISSOR_TEST));
}

// What the floor-shadow pass multiplies onto the floor: the shadow map's square and a soft
// contact shadow under the character.
struct FloorShadow {
  Vec2 center{0.0}, blob{1.0}, map_origin{0.0};
  double half_size = 0, map_size = 0;
  float blob_strength = 0;
};

// One vertex of a marker's quad, as shaders/overlay.vert reads it.
struct OverlayVertex {
  float pixel[2];  // top-down pixels
  float local[2];
  float depth;
  float color[4];
  float shape[4];  // radius (half width for lines), ring thickness, outline, kind
};

struct Renderer::Impl {
  // the programs, by the pass that uses them
  Program background, floor, copy;                                             // environment
  Program shadow, shadow_splat, skin_shadow, floor_shadow, floor_shadow_fade;  // shadows
  Program mesh, capsule, capsule_quad, ellipsoid, ellipsoid_quad, skin;        // character
  Program overlay;
  Program composite, composite_single;

  std::unique_ptr<SkinGpu> skin_gpu;         // the last skin drawn, uploaded
  std::unique_ptr<SkinGpu> skin_gpu_coarse;  // its coarse level of detail, when drawn
  const SkinGpu* skin_drawn = nullptr;       // the level drawn this frame
  std::vector<Rigid> bones;                  // its bone transforms, per frame
  std::unique_ptr<ShapeBatch> shapes;        // the link shapes, instanced
  Mesh floor_quad;
  GLuint empty_vao = 0, overlay_vao = 0, overlay_vbo = 0, composite_vao = 0, composite_vbo = 0;
  GLuint shadow_fbo = 0, shadow_map = 0;
  RenderTargets targets;
  std::vector<OverlayVertex> tested, on_top;  // overlay vertices, rebuilt per frame
  std::vector<unsigned char> tiles;           // the composite's tiles in use, per frame
  std::vector<float> composite_quads;         // their runs, pixels, two triangles each

  // what the environment in targets.env_fbo was drawn for
  struct EnvironmentKey {
    double camera[9] = {};  // yaw, pitch, distance, target, fov_y, shift
    int viewport[2] = {};
    double floor[3] = {};  // root x, root y, characteristic length; all 0 without a character
    bool operator==(const EnvironmentKey&) const = default;
  };
  EnvironmentKey env_key;

  ~Impl();

  // set-up (a current context): the GL objects of the passes that keep their own
  void create_overlay_buffers();
  void create_composite_buffers();
  bool create_shadow_map();  // false if its framebuffer is incomplete

  // environment_pass.cpp
  // Draws the background gradient and the floor grid into the environment's target, only when
  // the view changed since it was last drawn.
  void draw_environment(const Frame& frame);
  // Copies the environment into the target framebuffer, outside the cover.
  void copy_environment(const Frame& frame);

  // shadow_pass.cpp
  // Draws the shadow map of the character (within `bounds`) and returns where the floor shadows
  // fall.
  FloorShadow draw_shadow_map(const Frame& frame, const Aabb& bounds);
  // Multiplies the shadows onto the floor in the target framebuffer, outside the cover.
  void draw_floor_shadows(const Frame& frame, const FloorShadow& shadow);

  // character_pass.cpp
  // Chooses the skin's level of detail for this view (the coarse one while its cells are smaller
  // than kCoarseCellPixels on screen), uploads it if it is a new one, and its bones for this pose.
  void upload_skin(const Frame& frame);
  // The box the character's shapes (or skin) fill.
  Aabb character_bounds(const Frame& frame) const;
  // Draws the shapes and the skin, lit, into the bound character target.
  void draw_character(const Frame& frame);

  // overlay_pass.cpp
  // Builds the marker quads (tested, on_top): joints, pins, support polygon, centre of mass.
  void build_overlay(const Frame& frame);
  // Draws the markers into the bound character target, over the character.
  void draw_overlay(const Frame& frame) const;

  // render_targets.cpp
  // The viewport's rectangle that the character (in `bounds`) and its markers cover.
  ScreenRect character_rect(const Frame& frame, const Aabb& bounds) const;

  // composite_pass.cpp
  // The tiles of `rect` that the character's shapes and markers may cover, as quads.
  void build_composite_quads(const Frame& frame, const ScreenRect& rect);
  // Composes the character drawn in `rect` (none if empty) onto the target framebuffer.
  void draw_composite(const Frame& frame, const ScreenRect& rect) const;
};

}  // namespace marionette::render
