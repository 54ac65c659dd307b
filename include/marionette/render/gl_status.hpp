// What the other layers need of the GL state the renderer keeps: the error count of checked builds,
// KHR_debug reports, and waiting for the drawing to finish. The GL calls themselves stay inside
// src/render (gl.hpp).
#pragma once

namespace marionette::render {

// GL errors seen so far in this process (always 0 in release builds, which do not look).
int gl_error_count();
// Turns on KHR_debug error reports for the current context, if it has KHR_debug (checked builds).
void enable_gl_debug_output();
// Waits until the current context has finished every command given so far (glFinish).
void finish_drawing();

}  // namespace marionette::render
