// marionette render: one frame of a character, drawn as the posing window would draw it, to PNG.
#include <ostream>

#include "marionette/commandline/command.hpp"
#include "marionette/commandline/session_args.hpp"
#include "marionette/headless/offscreen.hpp"
#include "marionette/motion/skin.hpp"
#include "marionette/render/gl_status.hpp"

namespace marionette::cli {
namespace {

const Viewport kDefaultSize{800, 600};

int run(const ParsedArgs& args, std::ostream& out, std::ostream& err) {
  Result<PosingSession> session = session_from_args(args, kDefaultSize);
  if (!session) {
    err << "marionette render: " << session.error() << '\n';
    return kExitBadInput;
  }
  Result<std::unique_ptr<headless::OffscreenRenderer>> renderer =
      headless::OffscreenRenderer::create(session->viewport());
  if (!renderer) {
    err << "marionette render: " << renderer.error() << '\n';
    return kExitFailure;
  }
  Result<media::Image> image = (*renderer)->render(*session, args.has("ui"));
  if (!image) {
    err << "marionette render: " << image.error() << '\n';
    return kExitFailure;
  }
  const std::string path = *args.get("out");
  Result<void> written = media::write_png(*image, path);
  if (!written) {
    err << "marionette render: " << written.error() << '\n';
    return kExitFailure;
  }
  if (render::gl_error_count() > 0) {
    err << "marionette render: " << render::gl_error_count() << " OpenGL error(s), see above\n";
    return kExitFailure;
  }
  out << "wrote " << path << " (" << image->width << "x" << image->height << ", "
      << (*renderer)->samples() << "x MSAA, " << (*renderer)->renderer_name();
  if (const SkinMesh* skin = session->skin_visible() ? session->skin() : nullptr)
    out << "; skin of " << skin->positions.size() << " vertices, " << skin->indices.size() / 3
        << " triangles";
  out << ")\n";
  return kExitOk;
}

}  // namespace

Command render_command() {
  std::vector<OptionSpec> options = session_options(/*model_required=*/true);
  options.push_back({"ui", "", "draw the window's panel too"});
  options.push_back({"out", "FILE", "the PNG to write", false, true});
  return {"render",
          "draw one frame as the posing window would, without a window (OSMesa), to PNG",
          "marionette render --model FILE [--q a,b,...] [--pin ...] [--camera yaw,pitch,distance]\n"
          "                         [--size WxH] [--skin] [--ui] --out frame.png",
          "Draws the character at a pose with the window's renderer and shaders into an\n"
          "offscreen OSMesa context and writes a PNG. Pins are drawn in inverse-kinematics mode\n"
          "(the default when --pin is given), as markers at the body point and the target with a\n"
          "line between them. The camera defaults to the window's framing of the model. --skin\n"
          "draws the skinned mesh (linear blend skinning) instead of the rigid links.",
          options,
          run};
}

}  // namespace marionette::cli
