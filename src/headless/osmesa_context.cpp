#include "osmesa_context.hpp"

// glad first: it stands in for GL/gl.h, which osmesa.h would otherwise include
#include <glad/gl.h>

#include <GL/osmesa.h>

namespace marionette::headless {

Result<std::unique_ptr<OsmesaContext>> OsmesaContext::create(int width, int height) {
  std::unique_ptr<OsmesaContext> c(new OsmesaContext());
  const int attributes[] = {OSMESA_FORMAT,
                            OSMESA_RGBA,
                            OSMESA_DEPTH_BITS,
                            24,
                            OSMESA_STENCIL_BITS,
                            8,
                            OSMESA_PROFILE,
                            OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION,
                            3,
                            OSMESA_CONTEXT_MINOR_VERSION,
                            3,
                            0};
  c->context_ = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!c->context_) return make_error("OSMesa: cannot create an OpenGL 3.3 core context");
  Result<void> bound = c->resize(width, height);
  if (!bound) return make_error(bound.error());
  if (!gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress)))
    return make_error("OSMesa: cannot load the OpenGL functions (glad)");
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  c->renderer_ = name ? name : "unknown";
  return c;
}

OsmesaContext::~OsmesaContext() {
  if (!context_) return;
  OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(context_);
}

Result<void> OsmesaContext::resize(int width, int height) {
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  if (!OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
    return make_error("OSMesa: cannot bind a " + std::to_string(width) + "x" +
                      std::to_string(height) + " buffer");
  width_ = width;
  height_ = height;
  return {};
}

}  // namespace marionette::headless
