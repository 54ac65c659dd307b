// Frames without a window: an OSMesa context, the renderer and, for the panel, Dear ImGui, all
// used exactly as the window uses them, so a frame here is what the window would show.
#pragma once

#include <memory>

#include "marionette/headless/osmesa_context.hpp"
#include "marionette/media/image.hpp"
#include "marionette/numerics/result.hpp"
#include "marionette/render/renderer.hpp"
#include "marionette/session/posing_session.hpp"
#include "marionette/ui/panel.hpp"

struct ImGuiContext;

namespace marionette::headless {

class OffscreenRenderer {
 public:
  // Frames of the panel built for the first frame drawn with it (and after a change of size):
  // auto-sized ImGui windows take a frame or two to settle, as they do in the window. Later
  // frames build it once, as the window does every frame.
  static constexpr int kPanelWarmupFrames = 3;

  static Result<std::unique_ptr<OffscreenRenderer>> create(const Viewport& viewport);
  ~OffscreenRenderer();

  // The session drawn at its viewport (the context follows its size), with the panel if `ui`.
  Result<media::Image> render(PosingSession& session, bool ui,
                              const render::PanelStats& stats = {});

  // A scene of any kind, without the panel, at the scene's viewport.
  Result<media::Image> render_scene(const render::Scene& scene);

  int samples() const { return renderer_->samples(); }
  const std::string& renderer_name() const { return context_->renderer_name(); }

 private:
  OffscreenRenderer() = default;
  // Resizes the context's buffer to the viewport if it differs.
  Result<void> fit(const Viewport& viewport);
  std::unique_ptr<OsmesaContext> context_;
  std::unique_ptr<render::Renderer> renderer_;
  ImGuiContext* imgui_ = nullptr;  // created on the first frame with the panel
  Viewport panel_size_{0, 0};      // the size the panel was last built for
};

}  // namespace marionette::headless
