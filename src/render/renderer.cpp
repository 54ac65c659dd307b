#include "marionette/render/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <glm/gtc/type_ptr.hpp>
#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "gl.hpp"
#include "mesh.hpp"
#include "shader.hpp"
#include "shape_batch.hpp"
#include "skin_gpu.hpp"

namespace marionette::render {
namespace {

// --- look (colours are sRGB) ---
const glm::vec3 kBackgroundTop(0.45, 0.49, 0.55);
const glm::vec3 kBackgroundBottom(0.16, 0.17, 0.20);
const glm::vec3 kFloorColor(0.27, 0.285, 0.31);
const glm::vec3 kGridColor(0.60, 0.63, 0.68);
// The shadow on the floor: the shapes flattened onto z = 0 along four light directions spread over
// a small disc (radius in units of the light's height), one per channel of a small texture, which
// the floor samples (bilinear) and averages: a soft penumbra that widens away from contact, at a
// fill cost of a few thousand texels instead of the screen.
constexpr int kShadowMapSize = 256;  // texels per side
constexpr int kShadowPasses = 4;     // one per RGBA channel; kPasses in shaders/shadow.vert
constexpr double kShadowSpread = 0.10;
constexpr float kShadowOpacity = 0.34f;
constexpr float kBlobStrength = 0.35f;  // darkening of the soft contact shadow at its centre
// the contact shadow is drawn out to this many of its radii, where it darkens by
// kBlobStrength * exp(-2.5 * 1.5^2) = 0.1% (a third of a level of 255)
constexpr double kBlobReach = 1.5;
// the floor extends this many characteristic lengths from the root, and fades out from this
// fraction of that on
constexpr double kFloorHalfSize = 3.0;
constexpr float kFloorFadeFrom = 0.55f;
// the skin reaches a little beyond the link shapes (fillets at the joints), characteristic lengths
constexpr double kSkinBoundsMargin = 0.03;

// --- markers, pixels ---
constexpr float kJointRadius = 3.5f;
constexpr float kJointRing = 1.6f;  // ring thickness
constexpr float kPinPointRadius = 5.0f;
constexpr float kTargetRadius = 7.5f;
constexpr float kTargetRing = 2.4f;
constexpr float kHotGrowth = 2.5f;  // a hovered or dragged pin's markers grow by this
constexpr float kComRadius = 7.0f;
constexpr float kLineHalfWidth = 0.9f;
constexpr float kOutline = 1.2f;
constexpr float kAntialiasMargin = 1.5f;  // quads reach this far beyond a shape's edge
constexpr float kMarkerBias = 5.0f;       // markers are depth-tested this much nearer the eye
constexpr float kHiddenAlpha = 0.35f;     // opacity of the parts of markers behind surfaces
// a pin's line is drawn once this many pixels of it show between its two markers
constexpr double kLineMinPixels = 1.0;
// The composite reads the character's samples only in the tiles of its rectangle that something
// covers (a leg across the rectangle leaves most of it empty): tiles of this many pixels, a
// shape's bounds taken in up to kMaxShapePieces pieces along its longest axis, and this many
// pixels of margin around them for the anti-aliased edges.
constexpr int kCompositeTile = 16;
constexpr int kMaxShapePieces = 8;
constexpr double kCompositeMargin = 3.0;

const glm::vec4 kJointColor(0.96, 0.96, 0.94, 0.85);
const glm::vec4 kPinPointColor(0.94, 0.27, 0.22, 1.0);
const glm::vec4 kTargetColor(1.0, 0.83, 0.26, 1.0);
const glm::vec4 kPinLineColor(1.0, 0.90, 0.60, 0.85);
const glm::vec4 kComColor(0.97, 0.97, 0.97, 1.0);
const glm::vec4 kComLineColor(0.97, 0.97, 0.97, 0.45);
const glm::vec4 kSupportColor(0.45, 0.95, 0.55, 0.9);

enum MarkerKind { kDisc = 0, kLine = 1, kComSymbol = 2 };

struct OverlayVertex {
  float pixel[2];
  float local[2];
  float depth;
  float color[4];
  float shape[4];  // radius (half width for lines), ring thickness, outline, kind
};

glm::mat4 to_float(const Mat4& m) {
  return glm::mat4(m);
}

// Appends the two triangles of a quad around a marker at `pixel`.
void add_marker(std::vector<OverlayVertex>& out, const Vec2& pixel, float depth,
                const glm::vec4& color, float radius, float ring, int kind) {
  const float e = radius + 0.5f * ring + kOutline + kAntialiasMargin;
  const float corners[6][2] = {{-e, -e}, {e, -e}, {e, e}, {-e, -e}, {e, e}, {-e, e}};
  for (const auto& c : corners)
    out.push_back({{static_cast<float>(pixel.x) + c[0], static_cast<float>(pixel.y) + c[1]},
                   {c[0], c[1]},
                   depth,
                   {color.r, color.g, color.b, color.a},
                   {radius, ring, kOutline, static_cast<float>(kind)}});
}

// Appends a line from a to b (pixels), its depth interpolated between da and db.
void add_line(std::vector<OverlayVertex>& out, const Vec2& a, const Vec2& b, float da, float db,
              const glm::vec4& color) {
  const Vec2 d = b - a;
  const double length = glm::length(d);
  if (length < 1e-9) return;
  const Vec2 n = Vec2(-d.y, d.x) / length;
  const float e = kLineHalfWidth + kOutline + kAntialiasMargin;
  const Vec2 p[4] = {a - n * double(e), a + n * double(e), b + n * double(e), b - n * double(e)};
  const float across[4] = {-e, e, e, -e};
  const float depth[4] = {da, da, db, db};
  for (int k : {0, 1, 2, 0, 2, 3})
    out.push_back({{static_cast<float>(p[k].x), static_cast<float>(p[k].y)},
                   {0.0f, across[k]},
                   depth[k],
                   {color.r, color.g, color.b, color.a},
                   {kLineHalfWidth, 0.0f, kOutline, static_cast<float>(kLine)}});
}

// 10^k nearest below x: the grid's major spacing for a character of size x.
double decade_below(double x) {
  return std::pow(10.0, std::floor(std::log10(std::max(x, 1e-6))));
}

}  // namespace

struct Renderer::Impl {
  Program mesh, capsule, capsule_quad, ellipsoid, ellipsoid_quad, background, floor, floor_shadow,
      floor_shadow_fade, shadow, shadow_splat, overlay, composite, composite_single, copy;
  Program skin, skin_shadow;
  std::unique_ptr<SkinGpu> skin_gpu;   // the last skin drawn, uploaded
  std::vector<Rigid> bones;            // its bone transforms, per frame
  std::unique_ptr<ShapeBatch> shapes;  // the link shapes, instanced
  Mesh floor_quad;
  GLuint empty_vao = 0, overlay_vao = 0, overlay_vbo = 0, composite_vao = 0, composite_vbo = 0;
  // offscreen targets, viewport sized: the environment (background and floor, single-sampled,
  // kept while the camera stays) and the character (multisampled colour and depth); both are
  // textures the composite pass reads
  GLuint env_fbo = 0, env_color = 0;
  GLuint scene_fbo = 0, scene_color = 0, scene_depth = 0;
  GLuint shadow_fbo = 0, shadow_map = 0;
  int width = 0, height = 0;              // the viewport's (the environment's size)
  int scene_width = 0, scene_height = 0;  // the character's targets' (at least its rectangle)
  int max_samples = 0;
  int samples = 0;
  std::vector<OverlayVertex> tested, on_top;  // overlay vertices, rebuilt per frame
  std::vector<unsigned char> tiles;           // the composite's tiles in use, per frame
  std::vector<float> composite_quads;         // their runs, pixels, two triangles each

  // what the environment in env_fbo was drawn for
  struct EnvironmentKey {
    double camera[8] = {};
    int viewport[2] = {};
    double floor[3] = {};  // root x, root y, characteristic length; all 0 without a character
    bool operator==(const EnvironmentKey&) const = default;
  };
  EnvironmentKey env_key;
  bool env_valid = false;

  ~Impl() {
    skin_gpu.reset();
    shapes.reset();
    release_targets();
    if (empty_vao) glDeleteVertexArrays(1, &empty_vao);
    if (overlay_vao) glDeleteVertexArrays(1, &overlay_vao);
    if (overlay_vbo) glDeleteBuffers(1, &overlay_vbo);
    if (composite_vao) glDeleteVertexArrays(1, &composite_vao);
    if (composite_vbo) glDeleteBuffers(1, &composite_vbo);
    if (shadow_fbo) glDeleteFramebuffers(1, &shadow_fbo);
    if (shadow_map) glDeleteTextures(1, &shadow_map);
  }

  void release_targets() {
    release_scene_targets();
    if (env_fbo) glDeleteFramebuffers(1, &env_fbo);
    if (env_color) glDeleteTextures(1, &env_color);
    env_fbo = env_color = 0;
    width = height = 0;
    env_valid = false;
  }

  void release_scene_targets() {
    if (scene_fbo) glDeleteFramebuffers(1, &scene_fbo);
    if (scene_color) glDeleteTextures(1, &scene_color);
    if (scene_depth) glDeleteRenderbuffers(1, &scene_depth);
    scene_fbo = scene_color = scene_depth = 0;
    scene_width = scene_height = 0;
  }

  // A colour texture of one sample (nearest, for texelFetch) or a multisampled one.
  static GLuint color_texture(int samples, int w, int h) {
    GLuint t = 0;
    GL_CHECK(glGenTextures(1, &t));
    if (samples > 0) {
      GL_CHECK(glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, t));
      GL_CHECK(
          glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_RGBA8, w, h, GL_TRUE));
      GL_CHECK(glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0));
    } else {
      GL_CHECK(glBindTexture(GL_TEXTURE_2D, t));
      GL_CHECK(
          glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr));
      GL_CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST));
      GL_CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST));
      GL_CHECK(glBindTexture(GL_TEXTURE_2D, 0));
    }
    return t;
  }

  // (Re)creates the environment's target for a viewport size. False if it cannot be made.
  bool ensure_targets(int w, int h) {
    if (w == width && h == height && env_fbo) return true;
    release_targets();
    GL_CHECK(glGenFramebuffers(1, &env_fbo));
    GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, env_fbo));
    env_color = color_texture(0, w, h);
    GL_CHECK(
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, env_color, 0));
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
      release_targets();
      return false;
    }
    width = w;
    height = h;
    return true;
  }

  // Makes the character's targets at least w x h (they hold its rectangle, not the viewport:
  // llvmpipe's multisampled rendering costs by the target's size, not by what is drawn); falls
  // back to no MSAA if the multisampled framebuffer is incomplete. False if even that fails.
  bool ensure_scene_targets(int w, int h) {
    if (scene_fbo && w <= scene_width && h <= scene_height) return true;
    release_scene_targets();
    // grown in steps, so a character moving about does not reallocate every frame
    constexpr int kStep = 64;
    const int cw = std::min(std::max(w, scene_width) + kStep, width);
    const int ch = std::min(std::max(h, scene_height) + kStep, height);
    // exactly kWantedSamples (shaders/composite.frag resolves that many) or none
    for (int s : {max_samples >= kWantedSamples ? kWantedSamples : 0, 0}) {
      GL_CHECK(glGenFramebuffers(1, &scene_fbo));
      GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, scene_fbo));
      scene_color = color_texture(s, cw, ch);
      GL_CHECK(glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                      s > 0 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D,
                                      scene_color, 0));
      GL_CHECK(glGenRenderbuffers(1, &scene_depth));
      GL_CHECK(glBindRenderbuffer(GL_RENDERBUFFER, scene_depth));
      GL_CHECK(glRenderbufferStorageMultisample(GL_RENDERBUFFER, s, GL_DEPTH_COMPONENT32F, cw, ch));
      GL_CHECK(glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER,
                                         scene_depth));
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE) {
        samples = s;
        scene_width = cw;
        scene_height = ch;
        return true;
      }
      release_scene_targets();
    }
    return false;
  }

  // Builds the marker quads: joints, pins, centre of mass.
  void build_overlay(const Scene& scene, const glm::dmat4& view_projection) {
    tested.clear();
    on_top.clear();
    const OrbitCamera& cam = scene.camera;
    // normalised device depth of a point, moved toward the eye by kMarkerBias pixels
    auto depth_of = [&](const Vec3& p) {
      const Projection proj = world_to_pixel(cam, scene.viewport, p);
      const double bias = kMarkerBias * world_per_pixel(cam, scene.viewport, proj.depth);
      const glm::dvec4 clip = view_projection * glm::dvec4(p - bias * cam.forward(), 1.0);
      return static_cast<float>(std::clamp(clip.z / clip.w, -1.0, 1.0));
    };
    const Skeleton& s = *scene.skeleton;
    const Pose& pose = *scene.pose;
    if (scene.show_joints) {
      for (int i = 0; i < s.joint_count(); ++i) {
        if (s.joint_type(i) == JointType::kFixed) continue;
        const Projection p =
            world_to_pixel(cam, scene.viewport, pose.world_from_body[i].translation);
        if (p.in_front)
          add_marker(on_top, p.pixel, -1.0f, kJointColor, kJointRadius, kJointRing, kDisc);
      }
    }
    if (scene.show_pins) {
      for (int i = 0; i < static_cast<int>(scene.pins.size()); ++i) {
        const Pin& pin = scene.pins[i];
        if (pin.link < 0 || pin.link >= s.link_count()) continue;
        const Vec3 reached = point_world(pose, pin.link, pin.p_body);
        const Projection a = world_to_pixel(cam, scene.viewport, reached);
        const Projection b = world_to_pixel(cam, scene.viewport, pin.target);
        if (!a.in_front || !b.in_front) continue;
        const float grow = i == scene.hot_pin ? kHotGrowth : 0.0f;
        const float da = depth_of(reached), db = depth_of(pin.target);
        // the line runs between the two markers' edges
        const Vec2 along = b.pixel - a.pixel;
        const double length = glm::length(along);
        const double from = kPinPointRadius + grow, to = kTargetRadius + grow;
        if (length > kLineMinPixels + from + to)
          add_line(tested, a.pixel + along * (from / length), b.pixel - along * (to / length), da,
                   db, kPinLineColor);
        add_marker(tested, b.pixel, db, kTargetColor, kTargetRadius + grow, kTargetRing, kDisc);
        add_marker(tested, a.pixel, da, kPinPointColor, kPinPointRadius + grow, 0.0f, kDisc);
      }
    }
    // the support polygon: its edges and corners on the floor
    for (std::size_t i = 0; i < scene.support.size(); ++i) {
      const Vec3& a = scene.support[i];
      const Vec3& b = scene.support[(i + 1) % scene.support.size()];
      const Projection pa = world_to_pixel(cam, scene.viewport, a);
      const Projection pb = world_to_pixel(cam, scene.viewport, b);
      if (!pa.in_front || !pb.in_front) continue;
      if (scene.support.size() > 1)
        add_line(tested, pa.pixel, pb.pixel, depth_of(a), depth_of(b), kSupportColor);
      add_marker(tested, pa.pixel, depth_of(a), kSupportColor, 2.5f, 0.0f, kDisc);
    }
    if (scene.show_com) {
      const Vec3 com = center_of_mass(s, pose);
      const Vec3 floor_point(com.x, com.y, 0.0);
      const Projection c = world_to_pixel(cam, scene.viewport, com);
      const Projection f = world_to_pixel(cam, scene.viewport, floor_point);
      if (c.in_front && f.in_front) {
        add_line(tested, c.pixel, f.pixel, depth_of(com), depth_of(floor_point), kComLineColor);
        add_marker(tested, f.pixel, depth_of(floor_point), kComColor, 3.0f, 1.5f, kDisc);
      }
      if (c.in_front) add_marker(on_top, c.pixel, -1.0f, kComColor, kComRadius, 0.0f, kComSymbol);
    }
  }

  // The tiles of the rectangle [x0, x1) x [y0, y1) (GL's bottom-up pixels) that the character's
  // shapes and markers may cover, less those wholly within scene.covered, as quads in
  // composite_quads.
  void build_composite_quads(const Scene& scene, const glm::dmat4& view_projection, int x0, int y0,
                             int x1, int y1) {
    const int w = std::max(scene.viewport.width, 1), h = std::max(scene.viewport.height, 1);
    const int nx = (x1 - x0 + kCompositeTile - 1) / kCompositeTile;
    const int ny = (y1 - y0 + kCompositeTile - 1) / kCompositeTile;
    tiles.assign(static_cast<std::size_t>(nx) * ny, 0);
    // marks the tiles a pixel box overlaps (with the margin)
    auto mark = [&](double lo_x, double lo_y, double hi_x, double hi_y) {
      const int tx0 = std::max(int(std::floor((lo_x - kCompositeMargin - x0) / kCompositeTile)), 0);
      const int ty0 = std::max(int(std::floor((lo_y - kCompositeMargin - y0) / kCompositeTile)), 0);
      const int tx1 =
          std::min(int(std::floor((hi_x + kCompositeMargin - x0) / kCompositeTile)), nx - 1);
      const int ty1 =
          std::min(int(std::floor((hi_y + kCompositeMargin - y0) / kCompositeTile)), ny - 1);
      for (int ty = ty0; ty <= ty1; ++ty)
        std::fill_n(tiles.begin() + ty * nx + tx0, std::max(tx1 - tx0 + 1, 0), 1);
    };
    bool everywhere = scene.skin != nullptr;  // the skin reaches beyond the shapes
    const Skeleton& s = *scene.skeleton;
    for (int i = 0; i < s.link_count() && !everywhere; ++i) {
      for (const Shape& shape : s.link(i).shapes) {
        const Rigid world_from_shape = scene.pose->world_from_body[i] * shape.body_from_shape;
        // the shape's box in its frame, cut into pieces along its longest axis
        const Vec3& hs = shape.half_size;
        Vec3 e = hs;
        if (shape.type == ShapeType::kSphere) e = Vec3(hs.x);
        if (shape.type == ShapeType::kCylinder) e = Vec3(hs.x, hs.x, hs.z);
        if (shape.type == ShapeType::kCapsule) e = Vec3(hs.x, hs.x, hs.z + hs.x);
        int axis = 0;
        for (int k = 1; k < 3; ++k)
          if (e[k] > e[axis]) axis = k;
        const double thickest = std::max({e[(axis + 1) % 3], e[(axis + 2) % 3], 1e-9});
        const int pieces = std::clamp(int(std::ceil(e[axis] / thickest)), 1, kMaxShapePieces);
        Vec3 piece = e;
        piece[axis] = e[axis] / pieces;
        for (int p = 0; p < pieces && !everywhere; ++p) {
          Vec3 center(0.0);
          center[axis] = -e[axis] + (2 * p + 1) * piece[axis];
          double lo_x = w, lo_y = h, hi_x = 0, hi_y = 0;
          for (int k = 0; k < 8; ++k) {
            const Vec3 corner =
                center + Vec3((k & 1) ? piece.x : -piece.x, (k & 2) ? piece.y : -piece.y,
                              (k & 4) ? piece.z : -piece.z);
            const glm::dvec4 clip =
                view_projection * glm::dvec4(world_from_shape.apply(corner), 1.0);
            if (!(clip.w > 1e-9)) {
              everywhere = true;  // behind the eye: its image is unbounded
              break;
            }
            const double px = (0.5 * clip.x / clip.w + 0.5) * w,
                         py = (0.5 * clip.y / clip.w + 0.5) * h;
            lo_x = std::min(lo_x, px);
            hi_x = std::max(hi_x, px);
            lo_y = std::min(lo_y, py);
            hi_y = std::max(hi_y, py);
          }
          mark(lo_x, lo_y, hi_x, hi_y);
        }
      }
    }
    if (everywhere) std::fill(tiles.begin(), tiles.end(), 1);
    // the markers' triangles (top-down pixels)
    for (const auto* list : {&tested, &on_top})
      for (std::size_t v = 0; v + 3 <= list->size(); v += 3) {
        const OverlayVertex* t = list->data() + v;
        const double lo_x = std::min({t[0].pixel[0], t[1].pixel[0], t[2].pixel[0]});
        const double hi_x = std::max({t[0].pixel[0], t[1].pixel[0], t[2].pixel[0]});
        const double lo_y = h - std::max({t[0].pixel[1], t[1].pixel[1], t[2].pixel[1]});
        const double hi_y = h - std::min({t[0].pixel[1], t[1].pixel[1], t[2].pixel[1]});
        mark(lo_x, lo_y, hi_x, hi_y);
      }
    // what is painted over afterwards needs no composite
    const ScreenRect& c = scene.covered;
    if (!c.empty())
      for (int ty = 0; ty < ny; ++ty)
        for (int tx = 0; tx < nx; ++tx)
          if (x0 + tx * kCompositeTile >= c.x0 && x0 + (tx + 1) * kCompositeTile <= c.x1 &&
              y0 + ty * kCompositeTile >= c.y0 && y0 + (ty + 1) * kCompositeTile <= c.y1)
            tiles[ty * nx + tx] = 0;
    // each row's runs of marked tiles, one quad each
    composite_quads.clear();
    for (int ty = 0; ty < ny; ++ty)
      for (int tx = 0; tx < nx;) {
        if (!tiles[ty * nx + tx]) {
          ++tx;
          continue;
        }
        const int run = tx;
        while (tx < nx && tiles[ty * nx + tx]) ++tx;
        const float qx0 = float(x0 + run * kCompositeTile), qy0 = float(y0 + ty * kCompositeTile);
        const float qx1 = float(std::min(x0 + tx * kCompositeTile, x1));
        const float qy1 = float(std::min(y0 + (ty + 1) * kCompositeTile, y1));
        composite_quads.insert(composite_quads.end(),
                               {qx0, qy0, qx1, qy0, qx1, qy1, qx0, qy0, qx1, qy1, qx0, qy1});
      }
  }

  void draw_overlay_list(const std::vector<OverlayVertex>& list) const {
    if (list.empty()) return;
    GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo));
    GL_CHECK(glBufferData(GL_ARRAY_BUFFER,
                          static_cast<GLsizeiptr>(list.size() * sizeof(OverlayVertex)), list.data(),
                          GL_STREAM_DRAW));
    GL_CHECK(glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(list.size())));
  }
};

Renderer::Renderer(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Renderer::~Renderer() = default;

int Renderer::samples() const {
  return impl_->samples;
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
  GL_CHECK(glGenVertexArrays(1, &impl->overlay_vao));
  GL_CHECK(glGenBuffers(1, &impl->overlay_vbo));
  GL_CHECK(glBindVertexArray(impl->overlay_vao));
  GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, impl->overlay_vbo));
  const GLsizei stride = sizeof(OverlayVertex);
  const struct {
    GLuint location;
    GLint size;
    std::size_t offset;
  } attributes[] = {{0, 2, offsetof(OverlayVertex, pixel)},
                    {1, 2, offsetof(OverlayVertex, local)},
                    {2, 1, offsetof(OverlayVertex, depth)},
                    {3, 4, offsetof(OverlayVertex, color)},
                    {4, 4, offsetof(OverlayVertex, shape)}};
  for (const auto& a : attributes) {
    GL_CHECK(glEnableVertexAttribArray(a.location));
    GL_CHECK(glVertexAttribPointer(a.location, a.size, GL_FLOAT, GL_FALSE, stride,
                                   reinterpret_cast<const void*>(a.offset)));
  }
  GL_CHECK(glGenVertexArrays(1, &impl->composite_vao));
  GL_CHECK(glGenBuffers(1, &impl->composite_vbo));
  GL_CHECK(glBindVertexArray(impl->composite_vao));
  GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, impl->composite_vbo));
  GL_CHECK(glEnableVertexAttribArray(0));
  GL_CHECK(glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 2 * sizeof(float), nullptr));
  GL_CHECK(glBindVertexArray(0));
  GL_CHECK(glGetIntegerv(GL_MAX_SAMPLES, &impl->max_samples));

  GL_CHECK(glGenTextures(1, &impl->shadow_map));
  GL_CHECK(glBindTexture(GL_TEXTURE_2D, impl->shadow_map));
  GL_CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, kShadowMapSize, kShadowMapSize, 0, GL_RGBA,
                        GL_UNSIGNED_BYTE, nullptr));
  GL_CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR));
  GL_CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR));
  GL_CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE));
  GL_CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE));
  GL_CHECK(glBindTexture(GL_TEXTURE_2D, 0));
  GL_CHECK(glGenFramebuffers(1, &impl->shadow_fbo));
  GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, impl->shadow_fbo));
  GL_CHECK(glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D,
                                  impl->shadow_map, 0));
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return make_error("OpenGL: the shadow map framebuffer is incomplete");
  GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, 0));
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
  if (!r.ensure_targets(w, h)) return;
  const bool posed = scene.skeleton && scene.pose;
  const OrbitCamera& cam = scene.camera;
  const glm::dmat4 vp = projection_matrix(cam, scene.viewport) * view_matrix(cam);
  const glm::mat4 vpf = to_float(vp);
  // lights follow the camera: the key from above, behind and left of the viewer, the fill from
  // the right; the shadow's light is the key's, steepened (its xy offset per metre of height)
  const Vec3 f = cam.forward(), right = cam.right(), up(0, 0, 1);
  const Vec3 key = glm::normalize(-0.5 * right - 0.6 * f + 0.9 * up);
  const Vec3 fill = glm::normalize(0.85 * right - 0.3 * f - 0.2 * up);
  const Vec3 shadow_slope = Vec3(0.35 * key.x, 0.35 * key.y, 0.0);
  const double size = posed ? scene.skeleton->characteristic_length() : 1.0;
  const Vec3 root = posed ? scene.skeleton->center(0) : Vec3(0.0);
  GL_CHECK(glDisable(GL_SCISSOR_TEST));
  GL_CHECK(glDisable(GL_STENCIL_TEST));
  GL_CHECK(glDisable(GL_CULL_FACE));
  GL_CHECK(glDisable(GL_BLEND));
  GL_CHECK(glDisable(GL_DEPTH_TEST));
  GL_CHECK(glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE));
  GL_CHECK(glDepthMask(GL_TRUE));

  // the environment: background gradient and floor grid, drawn only when the view changed
  Impl::EnvironmentKey env_key{
      {cam.yaw, cam.pitch, cam.distance, cam.target.x, cam.target.y, cam.target.z, cam.fov_y, 0.0},
      {w, h},
      {posed ? root.x : 0.0, posed ? root.y : 0.0, posed ? size : 0.0}};
  if (!r.env_valid || !(env_key == r.env_key)) {
    GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, r.env_fbo));
    GL_CHECK(glViewport(0, 0, w, h));
    GL_CHECK(glUseProgram(r.background.id()));
    GL_CHECK(glUniform3fv(r.background.uniform("u_top"), 1, glm::value_ptr(kBackgroundTop)));
    GL_CHECK(glUniform3fv(r.background.uniform("u_bottom"), 1, glm::value_ptr(kBackgroundBottom)));
    GL_CHECK(glBindVertexArray(r.empty_vao));
    GL_CHECK(glDrawArrays(GL_TRIANGLES, 0, 3));
    if (posed) {
      const Program& fl = r.floor;
      GL_CHECK(glUseProgram(fl.id()));
      GL_CHECK(
          glUniformMatrix4fv(fl.uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(vpf)));
      GL_CHECK(glUniform2f(fl.uniform("u_viewport"), float(w), float(h)));
      GL_CHECK(glUniform3fv(fl.uniform("u_top"), 1, glm::value_ptr(kBackgroundTop)));
      GL_CHECK(glUniform3fv(fl.uniform("u_bottom"), 1, glm::value_ptr(kBackgroundBottom)));
      GL_CHECK(glUniform2f(fl.uniform("u_center"), float(root.x), float(root.y)));
      GL_CHECK(glUniform1f(fl.uniform("u_half_size"), float(kFloorHalfSize * size)));
      GL_CHECK(glUniform1f(fl.uniform("u_minor"), float(decade_below(size) / 10.0)));
      GL_CHECK(glUniform3fv(fl.uniform("u_floor_color"), 1, glm::value_ptr(kFloorColor)));
      GL_CHECK(glUniform3fv(fl.uniform("u_line_color"), 1, glm::value_ptr(kGridColor)));
      GL_CHECK(glUniform1f(fl.uniform("u_fade_from"), kFloorFadeFrom));
      r.floor_quad.draw();
    }
    r.env_key = env_key;
    r.env_valid = true;
  }

  // the skin, uploaded when it is a new one, and its bones for this pose
  const bool skinned = posed && scene.skin;
  if (skinned) {
    if (!r.skin_gpu || r.skin_gpu->serial() != scene.skin->serial)
      r.skin_gpu = std::make_unique<SkinGpu>(*scene.skin);
    skin_bone_transforms(*scene.skeleton, *scene.pose, r.bones);
    r.skin_gpu->set_bones(r.bones);
  }

  // what the composite pass needs: the shadows on the floor, the character's rectangle
  struct FloorShadow {
    Vec2 center{0.0}, blob{1.0}, map_origin{0.0};
    double half_size = 0, map_size = 0;
    float blob_strength = 0;
  } floor_shadow;
  int rect[4] = {0, 0, 0, 0};  // x0, y0, x1, y1, GL's bottom-up pixels; empty: no character

  // draws with `draw_call` where the viewport is not covered (scene.covered): in up to four
  // scissored rectangles around the cover, or everywhere when nothing covers it (for the
  // full-screen passes; the composite leaves out the covered tiles instead)
  const ScreenRect cover{std::clamp(scene.covered.x0, 0, w), std::clamp(scene.covered.y0, 0, h),
                         std::clamp(scene.covered.x1, 0, w), std::clamp(scene.covered.y1, 0, h)};
  auto outside_cover = [&](auto&& draw_call) {
    if (cover.empty()) {
      draw_call();
      return;
    }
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
  };

  // the environment copied to the target, and the character's shadows multiplied onto its floor;
  // done as soon as the shadow map is, so the rasteriser's threads fill the target while the
  // character is set up
  auto environment_to_target = [&](bool with_shadow) {
    GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, target_framebuffer));
    GL_CHECK(glViewport(0, 0, w, h));
    GL_CHECK(glBindVertexArray(r.empty_vao));
    GL_CHECK(glActiveTexture(GL_TEXTURE0));
    GL_CHECK(glUseProgram(r.copy.id()));
    GL_CHECK(glUniform1i(r.copy.uniform("u_image"), 0));
    GL_CHECK(glBindTexture(GL_TEXTURE_2D, r.env_color));
    outside_cover([] { GL_CHECK(glDrawArrays(GL_TRIANGLES, 0, 3)); });
    GL_CHECK(glEnable(GL_BLEND));
    if (with_shadow) {
      const FloorShadow& shadow = floor_shadow;
      GL_CHECK(glBlendFunc(GL_ZERO, GL_SRC_COLOR));
      // the fade's program only where the square reaches the floor's fading edge (its farthest
      // point is a corner): elsewhere the fade is exactly 0, and computing it per pixel would cost
      // a fifth of the pass
      const Vec2 from_floor = glm::abs(shadow.center - Vec2(root.x, root.y)) + shadow.half_size;
      const bool fades = glm::length(from_floor) > kFloorFadeFrom * kFloorHalfSize * size;
      const Program& fs = fades ? r.floor_shadow_fade : r.floor_shadow;
      GL_CHECK(glUseProgram(fs.id()));
      if (fades) GL_CHECK(glUniform1f(fs.uniform("u_fade_from"), kFloorFadeFrom));
      GL_CHECK(
          glUniformMatrix4fv(fs.uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(vpf)));
      GL_CHECK(glUniform2f(fs.uniform("u_center"), float(shadow.center.x), float(shadow.center.y)));
      GL_CHECK(glUniform1f(fs.uniform("u_half_size"), float(shadow.half_size)));
      GL_CHECK(glUniform2f(fs.uniform("u_floor_center"), float(root.x), float(root.y)));
      GL_CHECK(glUniform1f(fs.uniform("u_floor_half_size"), float(kFloorHalfSize * size)));
      GL_CHECK(
          glUniform2f(fs.uniform("u_blob_radius"), float(shadow.blob.x), float(shadow.blob.y)));
      GL_CHECK(glUniform1f(fs.uniform("u_blob_strength"), shadow.blob_strength));
      GL_CHECK(glUniform2f(fs.uniform("u_map_origin"), float(shadow.map_origin.x),
                           float(shadow.map_origin.y)));
      GL_CHECK(glUniform1f(fs.uniform("u_map_size"), float(shadow.map_size)));
      GL_CHECK(glUniform1f(fs.uniform("u_shadow_opacity"), kShadowOpacity));
      GL_CHECK(glUniform1i(fs.uniform("u_shadow_map"), 0));
      GL_CHECK(glBindTexture(GL_TEXTURE_2D, r.shadow_map));
      outside_cover([&] { r.floor_quad.draw(); });
    }
    GL_CHECK(glBindTexture(GL_TEXTURE_2D, 0));
    GL_CHECK(glDisable(GL_BLEND));
  };

  if (posed) {
    // the shadow map: the shapes flattened from four light directions, on a square of floor
    // around the character and where its shadow falls
    Aabb bounds = posed_bounds(*scene.skeleton, *scene.pose);
    if (skinned) {
      bounds.lo -= Vec3(kSkinBoundsMargin * size);
      bounds.hi += Vec3(kSkinBoundsMargin * size);
    }
    const Vec3 c = bounds.center();
    const Vec3 half = 0.5 * (bounds.hi - bounds.lo);
    const double reach = std::max(bounds.hi.z, 0.0) * (glm::length(shadow_slope) + kShadowSpread);
    const double map_half = std::max(half.x, half.y) + reach + 0.05 * size;
    glm::dmat4 map_from_world(1.0);
    map_from_world[0][0] = map_from_world[1][1] = 1.0 / map_half;
    map_from_world[3][0] = -c.x / map_half;
    map_from_world[3][1] = -c.y / map_half;
    map_from_world[2][2] = 0.0;
    GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, r.shadow_fbo));
    GL_CHECK(glViewport(0, 0, kShadowMapSize, kShadowMapSize));
    GL_CHECK(glClearColor(0, 0, 0, 0));
    GL_CHECK(glClear(GL_COLOR_BUFFER_BIT));
    const glm::mat4 mf = to_float(map_from_world);
    // the skin's pass (skinned), then the shapes' (all of them, or the skin's rigid ones)
    const bool shapes = !skinned || !scene.skin->rigid_shapes.empty();
    // a Vogel disc of directions (even coverage for any number of passes), one per channel, all
    // drawn at once: each shape instanced once per direction, the channels blended with GL_MAX
    float slopes[2 * kShadowPasses];
    for (int k = 0; k < kShadowPasses; ++k) {
      const double radius = kShadowSpread * std::sqrt((k + 0.5) / kShadowPasses);
      const double angle = k * 2.39996322972865332;  // the golden angle, radians
      slopes[2 * k] = float(shadow_slope.x + radius * std::cos(angle));
      slopes[2 * k + 1] = float(shadow_slope.y + radius * std::sin(angle));
    }
    GL_CHECK(glEnable(GL_BLEND));
    GL_CHECK(glBlendEquation(GL_MAX));
    GL_CHECK(glBlendFunc(GL_ONE, GL_ONE));
    if (shapes) r.shapes->collect(scene, /*lit=*/false, skinned ? scene.skin : nullptr);
    for (const Program* sh : {skinned ? &r.skin_shadow : nullptr, shapes ? &r.shadow : nullptr,
                              shapes ? &r.shadow_splat : nullptr}) {
      if (!sh) continue;
      GL_CHECK(glUseProgram(sh->id()));
      GL_CHECK(
          glUniformMatrix4fv(sh->uniform("u_map_from_world"), 1, GL_FALSE, glm::value_ptr(mf)));
      GL_CHECK(glUniform2fv(sh->uniform("u_slopes"), kShadowPasses, slopes));
      if (sh == &r.skin_shadow)
        r.skin_gpu->draw(kShadowPasses);
      else if (sh == &r.shadow)
        r.shapes->draw(kShadowPasses);
      else
        r.shapes->draw_splats(kShadowPasses);
    }
    GL_CHECK(glBlendEquation(GL_FUNC_ADD));
    GL_CHECK(glDisable(GL_BLEND));
    GL_CHECK(glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE));

    // the shadows the composite multiplies onto the floor: the map's and a soft contact shadow
    // under the character, fading with the contact as it rises off the floor
    const double blob_min = 0.08 * size;
    const Vec2 blob(std::max(half.x, blob_min) * 1.3, std::max(half.y, blob_min) * 1.3);
    const float lift = float(std::clamp(bounds.lo.z / (0.5 * size), 0.0, 1.0));
    floor_shadow = {Vec2(c.x, c.y),
                    blob,
                    Vec2(c.x - map_half, c.y - map_half),
                    std::max({map_half, kBlobReach * blob.x, kBlobReach * blob.y}),
                    2.0 * map_half,
                    kBlobStrength * (1.0f - lift)};
    environment_to_target(true);

    // the rectangle the character and its markers cover (the whole viewport if the eye is
    // inside its bounds), in GL's bottom-up pixels
    r.build_overlay(scene, vp);
    double x0 = w, y0 = h, x1 = 0, y1 = 0;
    bool whole = false;
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner((k & 1) ? bounds.hi.x : bounds.lo.x, (k & 2) ? bounds.hi.y : bounds.lo.y,
                        (k & 4) ? bounds.hi.z : bounds.lo.z);
      const Projection p = world_to_pixel(cam, scene.viewport, corner);
      if (!p.in_front) whole = true;
      x0 = std::min(x0, p.pixel.x);
      x1 = std::max(x1, p.pixel.x);
      y0 = std::min(y0, p.pixel.y);
      y1 = std::max(y1, p.pixel.y);
    }
    for (const auto* list : {&r.tested, &r.on_top})
      for (const OverlayVertex& v : *list) {
        x0 = std::min(x0, double(v.pixel[0]));
        x1 = std::max(x1, double(v.pixel[0]));
        y0 = std::min(y0, double(v.pixel[1]));
        y1 = std::max(y1, double(v.pixel[1]));
      }
    constexpr double kRectMargin = 2.0;  // pixels, for the anti-aliased edges
    const int rx0 = whole ? 0 : std::clamp(int(std::floor(x0 - kRectMargin)), 0, w);
    const int rx1 = whole ? w : std::clamp(int(std::ceil(x1 + kRectMargin)), 0, w);
    const int ry0 = whole ? 0 : std::clamp(h - int(std::ceil(y1 + kRectMargin)), 0, h);
    const int ry1 = whole ? h : std::clamp(h - int(std::floor(y0 - kRectMargin)), 0, h);

    if (rx1 > rx0 && ry1 > ry0 && r.ensure_scene_targets(rx1 - rx0, ry1 - ry0)) {
      // the character over transparent black, multisampled, in that rectangle only: the
      // target's corner is the rectangle's
      GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, r.scene_fbo));
      GL_CHECK(glViewport(-rx0, -ry0, w, h));
      GL_CHECK(glClearColor(0, 0, 0, 0));
      GL_CHECK(glClearDepth(1.0));
      GL_CHECK(glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT));  // all of it: the fast clear
      GL_CHECK(glEnable(GL_SCISSOR_TEST));
      GL_CHECK(glScissor(0, 0, rx1 - rx0, ry1 - ry0));
      GL_CHECK(glEnable(GL_DEPTH_TEST));
      GL_CHECK(glDepthFunc(GL_LEQUAL));
      GL_CHECK(glEnable(GL_CULL_FACE));
      GL_CHECK(glCullFace(GL_BACK));
      if (shapes) r.shapes->collect(scene, /*lit=*/true, skinned ? scene.skin : nullptr);
      const Program* lit_programs[6] = {
          skinned ? &r.skin : nullptr,          shapes ? &r.mesh : nullptr,
          shapes ? &r.ellipsoid_quad : nullptr, shapes ? &r.ellipsoid : nullptr,
          shapes ? &r.capsule_quad : nullptr,   shapes ? &r.capsule : nullptr};
      for (const Program* me : lit_programs) {
        if (!me) continue;
        GL_CHECK(glUseProgram(me->id()));
        GL_CHECK(
            glUniformMatrix4fv(me->uniform("u_view_projection"), 1, GL_FALSE, glm::value_ptr(vpf)));
        const glm::vec3 eye(cam.eye());
        GL_CHECK(glUniform3fv(me->uniform("u_eye"), 1, glm::value_ptr(eye)));
        GL_CHECK(glUniform3f(me->uniform("u_key_dir"), float(key.x), float(key.y), float(key.z)));
        GL_CHECK(
            glUniform3f(me->uniform("u_fill_dir"), float(fill.x), float(fill.y), float(fill.z)));
        if (me == &r.skin) {
          GL_CHECK(glUniform1i(me->uniform("u_highlight_bone"), scene.highlight_link));
          r.skin_gpu->draw(1);
        } else if (me == &r.mesh) {
          r.shapes->draw(1);
        } else {
          // the boxes' far faces (the rectangles face either way); the edge's coverage becomes
          // the sample mask, alpha then 1
          GL_CHECK(glUniform1f(me->uniform("u_pixel_angle"),
                               float(world_per_pixel(cam, scene.viewport, 1.0))));
          GL_CHECK(glUniform1i(me->uniform("u_samples"), r.samples));
          GL_CHECK(glCullFace(GL_FRONT));
          if (r.samples > 0) {
            GL_CHECK(glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE));
            GL_CHECK(glEnable(GL_SAMPLE_ALPHA_TO_ONE));
          }
          using Draw = ShapeBatch::RayCastDraw;
          if (me == &r.ellipsoid_quad || me == &r.capsule_quad) {
            const double t = std::tan(0.5 * cam.fov_y);
            const Vec3 ray_right = cam.right() * (t * scene.viewport.aspect());
            const Vec3 ray_up = cam.up() * t;
            GL_CHECK(glUniform3f(me->uniform("u_forward"), float(f.x), float(f.y), float(f.z)));
            GL_CHECK(glUniform3f(me->uniform("u_ray_right"), float(ray_right.x), float(ray_right.y),
                                 float(ray_right.z)));
            GL_CHECK(glUniform3f(me->uniform("u_ray_up"), float(ray_up.x), float(ray_up.y),
                                 float(ray_up.z)));
            GL_CHECK(glUniform2f(me->uniform("u_viewport"), float(w), float(h)));
            GL_CHECK(glDisable(GL_CULL_FACE));
            r.shapes->draw_ray_cast(me == &r.capsule_quad ? Draw::kCapsuleQuads
                                                          : Draw::kEllipsoidQuads);
            GL_CHECK(glEnable(GL_CULL_FACE));
          } else {
            r.shapes->draw_ray_cast(me == &r.capsule ? Draw::kCapsuleBoxes : Draw::kEllipsoidBoxes);
          }
          GL_CHECK(glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE));
          GL_CHECK(glDisable(GL_SAMPLE_ALPHA_TO_ONE));
          GL_CHECK(glCullFace(GL_BACK));
        }
      }
      GL_CHECK(glDisable(GL_CULL_FACE));

      // markers: the parts behind the character faint, then the visible parts, then those
      // always on top; blending onto transparent black leaves premultiplied colour
      const Program& ov = r.overlay;
      GL_CHECK(glUseProgram(ov.id()));
      GL_CHECK(glUniform2f(ov.uniform("u_viewport"), float(w), float(h)));
      GL_CHECK(glBindVertexArray(r.overlay_vao));
      GL_CHECK(glEnable(GL_BLEND));
      GL_CHECK(glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE,
                                   GL_ONE_MINUS_SRC_ALPHA));
      GL_CHECK(glDepthMask(GL_FALSE));
      GL_CHECK(glDepthFunc(GL_GREATER));
      GL_CHECK(glUniform1f(ov.uniform("u_alpha"), kHiddenAlpha));
      r.draw_overlay_list(r.tested);
      GL_CHECK(glDepthFunc(GL_LEQUAL));
      GL_CHECK(glUniform1f(ov.uniform("u_alpha"), 1.0f));
      r.draw_overlay_list(r.tested);
      GL_CHECK(glDisable(GL_DEPTH_TEST));
      r.draw_overlay_list(r.on_top);
      GL_CHECK(glDepthMask(GL_TRUE));
      GL_CHECK(glDepthFunc(GL_LESS));
      GL_CHECK(glDisable(GL_BLEND));

      GL_CHECK(glDisable(GL_SCISSOR_TEST));
      r.build_composite_quads(scene, vp, rx0, ry0, rx1, ry1);
      rect[0] = rx0;
      rect[1] = ry0;
      rect[2] = rx1;
      rect[3] = ry1;
    }
  }

  if (!posed) environment_to_target(false);
  GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, target_framebuffer));
  GL_CHECK(glViewport(0, 0, w, h));
  GL_CHECK(glEnable(GL_BLEND));
  if (rect[2] > rect[0] && rect[3] > rect[1] && !r.composite_quads.empty()) {
    GL_CHECK(glBlendFunc(GL_ONE, GL_ONE_MINUS_SRC_ALPHA));
    const Program& co = r.samples > 0 ? r.composite : r.composite_single;
    GL_CHECK(glUseProgram(co.id()));
    GL_CHECK(glUniform2f(co.uniform("u_viewport"), float(w), float(h)));
    GL_CHECK(glUniform1i(co.uniform("u_character"), 0));
    GL_CHECK(glUniform2i(co.uniform("u_origin"), rect[0], rect[1]));
    const GLenum kind = r.samples > 0 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D;
    GL_CHECK(glActiveTexture(GL_TEXTURE0));
    GL_CHECK(glBindTexture(kind, r.scene_color));
    GL_CHECK(glBindVertexArray(r.composite_vao));
    GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, r.composite_vbo));
    GL_CHECK(glBufferData(GL_ARRAY_BUFFER,
                          static_cast<GLsizeiptr>(r.composite_quads.size() * sizeof(float)),
                          r.composite_quads.data(), GL_STREAM_DRAW));
    GL_CHECK(glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(r.composite_quads.size() / 2)));
    GL_CHECK(glBindTexture(kind, 0));
  }
  GL_CHECK(glDisable(GL_BLEND));

  // leave the target bound and the state plain, for Dear ImGui and glReadPixels
  GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, target_framebuffer));
  GL_CHECK(glViewport(0, 0, w, h));
  GL_CHECK(glBindVertexArray(0));
  GL_CHECK(glUseProgram(0));
  GL_CHECK(glDisable(GL_DEPTH_TEST));
  GL_CHECK(glDisable(GL_BLEND));
  GL_CHECK(glDisable(GL_SCISSOR_TEST));
}

}  // namespace marionette::render
