// The renderer's offscreen framebuffers: the environment's (background and floor, viewport sized,
// single-sampled, kept while the camera stays) and the character's (multisampled colour and
// depth, sized to the screen rectangle it covers). Both are textures the composite pass reads.
#pragma once

#include "gl.hpp"
#include "marionette/render/renderer.hpp"

namespace marionette::render {

struct RenderTargets {
  GLuint env_fbo = 0, env_color = 0;
  GLuint scene_fbo = 0, scene_color = 0, scene_depth = 0;
  int width = 0, height = 0;              // the viewport's (the environment's size)
  int scene_width = 0, scene_height = 0;  // the character's targets' (at least its rectangle)
  int max_samples = 0;                    // GL_MAX_SAMPLES, read once the context is current
  int samples = 0;                        // of the character's target: kWantedSamples or 0
  // env_color holds the environment drawn for the renderer's key (cleared when it is remade)
  bool env_valid = false;

  RenderTargets() = default;
  ~RenderTargets();
  RenderTargets(const RenderTargets&) = delete;
  RenderTargets& operator=(const RenderTargets&) = delete;

  // (Re)creates the environment's target for a viewport size. False if it cannot be made.
  bool ensure_environment(int w, int h);
  // Makes the character's targets at least w x h; falls back to no MSAA if the multisampled
  // framebuffer is incomplete. False if even that fails.
  bool ensure_character(int w, int h);
  // Binds the character's target for the viewport-sized image w x h, its corner at `rect`'s,
  // clears it to transparent black and scissors drawing to `rect`.
  void bind_character(const ScreenRect& rect, int w, int h) const;

  // Deletes both targets (and with them the environment drawn).
  void release();
  // Deletes the character's targets.
  void release_character();
};

}  // namespace marionette::render
