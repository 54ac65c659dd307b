#include "gl.hpp"

#include <atomic>
#include <cstdio>
#include <cstring>

namespace marionette::render {
namespace {

// Error reports printed per process; later errors are only counted.
constexpr int kMaxReports = 20;

std::atomic<int> g_errors{0};

// The path from the repository root ("src/render/renderer.cpp"), for short messages.
const char* short_path(const char* file) {
  const char* s = std::strstr(file, "src/");
  return s ? s : file;
}

void report(const char* what) {
  const int n = ++g_errors;
  if (n <= kMaxReports) std::fprintf(stderr, "%s\n", what);
}

#ifdef MARIONETTE_GL_CHECK
void GLAD_API_PTR on_debug_message(GLenum, GLenum type, GLuint, GLenum severity, GLsizei,
                                   const GLchar* message, const void*) {
  if (type != GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_NOTIFICATION) return;
  char line[512];
  std::snprintf(line, sizeof line, "GL error (debug output): %s", message);
  report(line);
}
#endif

}  // namespace

const char* gl_error_name(GLenum error) {
  switch (error) {
    case GL_INVALID_ENUM:
      return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE:
      return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION:
      return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION:
      return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY:
      return "GL_OUT_OF_MEMORY";
    default:
      return "GL error";
  }
}

void check_gl_error(const char* call, const char* file, int line) {
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError()) {
    char text[512];
    std::snprintf(text, sizeof text, "%s:%d: GL error %s after %s", short_path(file), line,
                  gl_error_name(e), call);
    report(text);
  }
}

int gl_error_count() {
  return g_errors.load();
}

void enable_gl_debug_output() {
#ifdef MARIONETTE_GL_CHECK
  if (!GLAD_GL_KHR_debug) return;
  glEnable(GL_DEBUG_OUTPUT);
  glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  glDebugMessageCallback(on_debug_message, nullptr);
#endif
}

void finish_drawing() {
  GL_CHECK(glFinish());
}

}  // namespace marionette::render
