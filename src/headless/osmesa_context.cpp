#include "marionette/headless/osmesa_context.hpp"

// glad first: it stands in for GL/gl.h, which osmesa.h would otherwise include
#include <glad/gl.h>

#include <GL/osmesa.h>
#include <dlfcn.h>

namespace marionette::headless {

namespace {

// libOSMesa is opened when the first offscreen context is made, not linked: it pulls in LLVM
// (llvmpipe), whose relocations alone cost ~45 MB of resident memory at start-up, which every
// command (`solve`, `fk`, ...) would otherwise pay without drawing anything.
constexpr const char* kOsmesaLibrary = "libOSMesa.so.8";

struct OsmesaApi {
  decltype(&OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc_address = nullptr;
};

template <typename F>
bool find(void* library, const char* name, F& out) {
  out = reinterpret_cast<F>(dlsym(library, name));
  return out != nullptr;
}

// The entry points, loaded once (the library stays open for the process's life); an error is
// one line saying what is missing.
Result<const OsmesaApi*> osmesa_api() {
  static OsmesaApi api;
  static std::string error = [] {
    void* library = dlopen(kOsmesaLibrary, RTLD_NOW | RTLD_LOCAL);
    if (!library)
      return std::string("OSMesa: cannot load ") + kOsmesaLibrary +
             " (apt-get install libosmesa6): " + dlerror();
    const bool all = find(library, "OSMesaCreateContextAttribs", api.create_context_attribs) &&
                     find(library, "OSMesaMakeCurrent", api.make_current) &&
                     find(library, "OSMesaDestroyContext", api.destroy_context) &&
                     find(library, "OSMesaGetProcAddress", api.get_proc_address);
    return all ? std::string() : std::string("OSMesa: ") + kOsmesaLibrary + " lacks an entry point";
  }();
  if (!error.empty()) return make_error(error);
  return &api;
}

// glad's loader: OSMesaGetProcAddress through the loaded library
GLADapiproc get_proc(const char* name) {
  return reinterpret_cast<GLADapiproc>((*osmesa_api())->get_proc_address(name));
}

}  // namespace

Result<std::unique_ptr<OsmesaContext>> OsmesaContext::create(int width, int height) {
  Result<const OsmesaApi*> api = osmesa_api();
  if (!api) return make_error(api.error());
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
  c->context_ = (*api)->create_context_attribs(attributes, nullptr);
  if (!c->context_) return make_error("OSMesa: cannot create an OpenGL 3.3 core context");
  Result<void> bound = c->resize(width, height);
  if (!bound) return make_error(bound.error());
  if (!gladLoadGL(get_proc)) return make_error("OSMesa: cannot load the OpenGL functions (glad)");
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  c->renderer_ = name ? name : "unknown";
  return c;
}

OsmesaContext::~OsmesaContext() {
  if (!context_) return;
  const OsmesaApi* api = *osmesa_api();  // loaded: a context exists
  api->make_current(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  api->destroy_context(context_);
}

Result<void> OsmesaContext::resize(int width, int height) {
  buffer_.assign(static_cast<std::size_t>(width) * height * 4, 0);
  if (!(*osmesa_api())->make_current(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height))
    return make_error("OSMesa: cannot bind a " + std::to_string(width) + "x" +
                      std::to_string(height) + " buffer");
  width_ = width;
  height_ = height;
  return {};
}

}  // namespace marionette::headless
