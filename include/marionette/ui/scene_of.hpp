// The scene the posing window shows for a session: what the renderer draws of it.
#pragma once

#include "marionette/render/renderer.hpp"
#include "marionette/session/posing_session.hpp"

namespace marionette::render {

// Pins in inverse mode, hover highlights, the support polygon with balance on, the skin if shown.
Scene scene_of(const PosingSession& session);

}  // namespace marionette::render
