// An OSMesa (software, llvmpipe) OpenGL 3.3+ core context drawing into memory, with glad loaded
// for it. Context creation for the headless path lives here and nowhere else.
//
// One context type per process: a process that made a GLFW context current must not also use
// this one (and vice versa); `marionette` only ever creates one of them.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "marionette/numerics/result.hpp"

struct osmesa_context;

namespace marionette::headless {

class OsmesaContext {
 public:
  // Creates a core-profile context with a width x height RGBA buffer (24-bit depth, 8-bit
  // stencil), makes it current and loads the GL functions. Fails with one line if OSMesa cannot
  // give a 3.3 core context.
  static Result<std::unique_ptr<OsmesaContext>> create(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Re-binds the context to a buffer of a new size (framebuffer 0 then has that size).
  Result<void> resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }
  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)".
  const std::string& renderer_name() const { return renderer_; }

 private:
  OsmesaContext() = default;
  osmesa_context* context_ = nullptr;
  std::vector<unsigned char> buffer_;  // RGBA, bottom row first
  int width_ = 0, height_ = 0;
  std::string renderer_;
};

}  // namespace marionette::headless
