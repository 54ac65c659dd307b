// OpenGL for the render layer: the glad loader's declarations and GL error checks.
//
// GL_CHECK(statement) runs a GL call and, in checked builds (MARIONETTE_GL_CHECK: Debug and
// RelWithDebInfo), reports any GL error it raised as "FILE:LINE: GL error NAME after CALL" on
// stderr and counts it. Checked builds also route KHR_debug error messages (from any GL call,
// including Dear ImGui's) to the same report and count. Release builds do neither.
#pragma once

#include <glad/gl.h>

#include "marionette/render/gl_status.hpp"

namespace marionette::render {

// Reports and counts the GL errors pending after `call` (checked builds call this from GL_CHECK).
void check_gl_error(const char* call, const char* file, int line);
// "GL_INVALID_ENUM" etc.
const char* gl_error_name(GLenum error);

}  // namespace marionette::render

#ifdef MARIONETTE_GL_CHECK
#define GL_CHECK(statement)                                               \
  do {                                                                    \
    statement;                                                            \
    ::marionette::render::check_gl_error(#statement, __FILE__, __LINE__); \
  } while (0)
#else
#define GL_CHECK(statement) \
  do {                      \
    statement;              \
  } while (0)
#endif
