// The renderer's offscreen framebuffers (the environment's and the character's multisampled one),
// their sizes, and the screen rectangle of the character that the multisampled one is sized to.
#include "render_targets.hpp"

#include <algorithm>
#include <cmath>

#include "renderer_impl.hpp"

namespace marionette::render {
namespace {

// A colour texture of one sample (nearest, for texelFetch) or a multisampled one.
GLuint color_texture(int samples, int w, int h) {
  GLuint t = 0;
  GL_CHECK(glGenTextures(1, &t));
  if (samples > 0) {
    GL_CHECK(glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, t));
    GL_CHECK(glTexImage2DMultisample(GL_TEXTURE_2D_MULTISAMPLE, samples, GL_RGBA8, w, h, GL_TRUE));
    GL_CHECK(glBindTexture(GL_TEXTURE_2D_MULTISAMPLE, 0));
  } else {
    GL_CHECK(glBindTexture(GL_TEXTURE_2D, t));
    GL_CHECK(glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr));
    GL_CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST));
    GL_CHECK(glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST));
    GL_CHECK(glBindTexture(GL_TEXTURE_2D, 0));
  }
  return t;
}

}  // namespace

RenderTargets::~RenderTargets() {
  release();
}

void RenderTargets::release() {
  release_character();
  if (env_fbo) glDeleteFramebuffers(1, &env_fbo);
  if (env_color) glDeleteTextures(1, &env_color);
  env_fbo = env_color = 0;
  width = height = 0;
  env_valid = false;
}

void RenderTargets::release_character() {
  if (scene_fbo) glDeleteFramebuffers(1, &scene_fbo);
  if (scene_color) glDeleteTextures(1, &scene_color);
  if (scene_depth) glDeleteRenderbuffers(1, &scene_depth);
  scene_fbo = scene_color = scene_depth = 0;
  scene_width = scene_height = 0;
}

bool RenderTargets::ensure_environment(int w, int h) {
  if (w == width && h == height && env_fbo) return true;
  release();
  GL_CHECK(glGenFramebuffers(1, &env_fbo));
  GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, env_fbo));
  env_color = color_texture(0, w, h);
  GL_CHECK(
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, env_color, 0));
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    release();
    return false;
  }
  width = w;
  height = h;
  return true;
}

// The character's targets hold its rectangle, not the viewport: llvmpipe's multisampled
// rendering costs by the target's size, not by what is drawn.
bool RenderTargets::ensure_character(int w, int h) {
  if (scene_fbo && w <= scene_width && h <= scene_height) return true;
  release_character();
  // grown in steps, so a character moving about does not reallocate every frame
  constexpr int kStep = 64;
  const int cw = std::min(std::max(w, scene_width) + kStep, width);
  const int ch = std::min(std::max(h, scene_height) + kStep, height);
  // exactly kWantedSamples (shaders/composite.frag resolves that many) or none
  constexpr int kWanted = Renderer::kWantedSamples;
  for (int s : {max_samples >= kWanted ? kWanted : 0, 0}) {
    GL_CHECK(glGenFramebuffers(1, &scene_fbo));
    GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, scene_fbo));
    scene_color = color_texture(s, cw, ch);
    GL_CHECK(glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                    s > 0 ? GL_TEXTURE_2D_MULTISAMPLE : GL_TEXTURE_2D, scene_color,
                                    0));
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
    release_character();
  }
  return false;
}

void RenderTargets::bind_character(const ScreenRect& rect, int w, int h) const {
  // the character over transparent black, multisampled, in that rectangle only: the target's
  // corner is the rectangle's
  GL_CHECK(glBindFramebuffer(GL_FRAMEBUFFER, scene_fbo));
  GL_CHECK(glViewport(-rect.x0, -rect.y0, w, h));
  GL_CHECK(glClearColor(0, 0, 0, 0));
  GL_CHECK(glClearDepth(1.0));
  GL_CHECK(glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT));  // all of it: the fast clear
  GL_CHECK(glEnable(GL_SCISSOR_TEST));
  GL_CHECK(glScissor(0, 0, rect.x1 - rect.x0, rect.y1 - rect.y0));
}

// The rectangle the character and its markers cover (the whole viewport if the eye is inside its
// bounds), in GL's bottom-up pixels.
ScreenRect Renderer::Impl::character_rect(const Frame& frame, const Aabb& bounds) const {
  const OrbitCamera& cam = frame.scene.camera;
  const int w = frame.width, h = frame.height;
  double x0 = w, y0 = h, x1 = 0, y1 = 0;
  bool whole = false;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner((k & 1) ? bounds.hi.x : bounds.lo.x, (k & 2) ? bounds.hi.y : bounds.lo.y,
                      (k & 4) ? bounds.hi.z : bounds.lo.z);
    const Projection p = world_to_pixel(cam, frame.scene.viewport, corner);
    if (!p.in_front) whole = true;
    x0 = std::min(x0, p.pixel.x);
    x1 = std::max(x1, p.pixel.x);
    y0 = std::min(y0, p.pixel.y);
    y1 = std::max(y1, p.pixel.y);
  }
  for (const auto* list : {&tested, &on_top})
    for (const OverlayVertex& v : *list) {
      x0 = std::min(x0, double(v.pixel[0]));
      x1 = std::max(x1, double(v.pixel[0]));
      y0 = std::min(y0, double(v.pixel[1]));
      y1 = std::max(y1, double(v.pixel[1]));
    }
  constexpr double kRectMargin = 2.0;  // pixels, for the anti-aliased edges
  ScreenRect rect;
  rect.x0 = whole ? 0 : std::clamp(int(std::floor(x0 - kRectMargin)), 0, w);
  rect.x1 = whole ? w : std::clamp(int(std::ceil(x1 + kRectMargin)), 0, w);
  rect.y0 = whole ? 0 : std::clamp(h - int(std::ceil(y1 + kRectMargin)), 0, h);
  rect.y1 = whole ? h : std::clamp(h - int(std::floor(y0 - kRectMargin)), 0, h);
  return rect;
}

}  // namespace marionette::render
