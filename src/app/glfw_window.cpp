#include "marionette/app/glfw_window.hpp"

// glad before GLFW, so GLFW does not pull in the system GL header
#include <glad/gl.h>

#include <GLFW/glfw3.h>

#include <dlfcn.h>

#include <cstdlib>

namespace marionette::app {
namespace {

std::string g_last_error;

void on_glfw_error(int, const char* description) {
  g_last_error = description ? description : "unknown error";
}

}  // namespace

// In sanitizer builds, keeps the libraries GLFW loads at run time (libGL, and through it the GL
// driver; the X extension libraries; the Vulkan loader) in the process after glfwTerminate
// unloads them, so that
// LeakSanitizer can name their own allocations at exit and tests/lsan.supp can leave them out;
// unloaded, they would show as leaks from an "<unknown module>".
void keep_window_libraries_loaded() {
#if defined(__SANITIZE_ADDRESS__)
  static const bool loaded = [] {
    for (const char* name :
         {"libGL.so.1", "libGLX_mesa.so.0", "libglapi.so.0",
          "/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so", "libXext.so.6", "libXfixes.so.3",
          "libX11-xcb.so.1", "libXcursor.so.1", "libXi.so.6", "libXinerama.so.1", "libXrandr.so.2",
          "libXrender.so.1", "libXxf86vm.so.1", "libvulkan.so.1"})
      dlopen(name, RTLD_NOW | RTLD_LOCAL);
    return true;
  }();
  (void)loaded;
#endif
}

bool display_available(std::string& why) {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    why = "no display (DISPLAY is not set)";
    return false;
  }
  glfwSetErrorCallback(on_glfw_error);
  keep_window_libraries_loaded();
  if (!glfwInit()) {
    why = "cannot use the display " + std::string(display) + " (" + g_last_error + ")";
    return false;
  }
  // GLFW stays initialised for GlfwWindow::open: closing the connection and opening another can
  // fail when this was the server's only client, as an X server resets when its last one leaves
  return true;
}

Result<std::unique_ptr<GlfwWindow>> GlfwWindow::open(const Viewport& size,
                                                     const std::string& title) {
  glfwSetErrorCallback(on_glfw_error);
  keep_window_libraries_loaded();
  if (!glfwInit()) return make_error("GLFW: " + g_last_error);
  std::unique_ptr<GlfwWindow> w(new GlfwWindow());
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, 0);  // the renderer does its own MSAA, as it does offscreen
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
#ifdef MARIONETTE_GL_CHECK
  glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
#endif
  w->window_ = glfwCreateWindow(size.width, size.height, title.c_str(), nullptr, nullptr);
  if (!w->window_)
    return make_error("GLFW: cannot open an OpenGL 3.3 window (" + g_last_error + ")");
  glfwMakeContextCurrent(w->window_);
  if (!gladLoadGL(glfwGetProcAddress)) return make_error("cannot load the OpenGL functions (glad)");
  glfwSwapInterval(1);
  const auto* name = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  w->renderer_ = name ? name : "unknown";
  return w;
}

GlfwWindow::~GlfwWindow() {
  if (window_) {
    glfwMakeContextCurrent(nullptr);
    glfwDestroyWindow(window_);
  }
  glfwTerminate();
#if defined(__SANITIZE_ADDRESS__)
  // glibc keeps the last failed dlopen's message (GLFW and Mesa probe for optional libraries) on
  // the heap where LeakSanitizer cannot see it; reading it twice frees it
  while (dlerror() != nullptr) {
  }
#endif
}

}  // namespace marionette::app
