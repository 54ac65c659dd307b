#include "marionette/headless/offscreen.hpp"

#include <cfloat>

#include "marionette/render/framebuffer.hpp"
#include "marionette/render/gl_status.hpp"
#include "marionette/render/imgui_setup.hpp"
#include "marionette/ui/scene_of.hpp"

namespace marionette::headless {
namespace {

// The frame interval ImGui is told about (the window runs at about this rate).
constexpr float kUiFrameSeconds = 1.0f / 60.0f;

}  // namespace

Result<std::unique_ptr<OffscreenRenderer>> OffscreenRenderer::create(const Viewport& viewport) {
  std::unique_ptr<OffscreenRenderer> r(new OffscreenRenderer());
  Result<std::unique_ptr<OsmesaContext>> context =
      OsmesaContext::create(viewport.width, viewport.height);
  if (!context) return make_error(context.error());
  r->context_ = std::move(context).value();
  render::enable_gl_debug_output();
  Result<std::unique_ptr<render::Renderer>> renderer = render::Renderer::create();
  if (!renderer) return make_error(renderer.error());
  r->renderer_ = std::move(renderer).value();
  return r;
}

OffscreenRenderer::~OffscreenRenderer() {
  // GL objects go before the context that owns them
  if (imgui_) {
    render::shutdown_imgui_gl();
    ImGui::DestroyContext(imgui_);
  }
  renderer_.reset();
}

Result<void> OffscreenRenderer::fit(const Viewport& v) {
  if (v.width == context_->width() && v.height == context_->height()) return {};
  return context_->resize(v.width, v.height);
}

Result<media::Image> OffscreenRenderer::render_scene(const render::Scene& scene) {
  Result<void> fitted = fit(scene.viewport);
  if (!fitted) return make_error(fitted.error());
  renderer_->draw(scene, 0);
  render::finish_drawing();
  return render::read_framebuffer(scene.viewport.width, scene.viewport.height);
}

Result<media::Image> OffscreenRenderer::render(PosingSession& session, bool ui,
                                               const render::PanelStats& stats) {
  const Viewport& v = session.viewport();
  Result<void> fitted = fit(v);
  if (!fitted) return make_error(fitted.error());
  if (!ui) {
    renderer_->draw(render::scene_of(session), 0);
  } else {
    if (!imgui_) {
      imgui_ = render::create_imgui_context();
      if (!render::init_imgui_gl()) return make_error("Dear ImGui: the OpenGL 3 backend failed");
    }
    ImGui::SetCurrentContext(imgui_);
    ImGuiIO& io = ImGui::GetIO();
    io.DisplaySize = ImVec2(static_cast<float>(v.width), static_cast<float>(v.height));
    io.DisplayFramebufferScale = ImVec2(1.0f, 1.0f);
    io.DeltaTime = kUiFrameSeconds;
    io.MousePos = ImVec2(-FLT_MAX, -FLT_MAX);  // no cursor: nothing hovered
    const bool settled = panel_size_.width == v.width && panel_size_.height == v.height;
    panel_size_ = v;
    render::PanelRect panel;
    for (int frame = 0; frame < (settled ? 1 : kPanelWarmupFrames); ++frame) {
      render::new_imgui_gl_frame();
      ImGui::NewFrame();
      panel = render::build_panel(session, stats);
      ImGui::Render();
    }
    // the scene, then the panel over it: what the panel covers is not drawn twice
    render::Scene scene = render::scene_of(session);
    scene.covered = render::panel_pixels(panel);
    renderer_->draw(scene, 0);
    render::draw_imgui_gl(panel);
  }
  render::finish_drawing();
  return render::read_framebuffer(v.width, v.height);
}

}  // namespace marionette::headless
