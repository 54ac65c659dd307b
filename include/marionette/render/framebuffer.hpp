// Reading back what the renderer drew.
#pragma once

#include "marionette/media/image.hpp"

namespace marionette::render {

// The current read framebuffer's colour (glReadPixels), top row first. Needs a current context.
media::Image read_framebuffer(int width, int height);

}  // namespace marionette::render
