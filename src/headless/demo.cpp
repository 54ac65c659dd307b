#include "demo.hpp"

#include <ostream>

#include "command.hpp"
#include "offscreen.hpp"
#include "session_args.hpp"

namespace marionette::cli {
namespace {

const Viewport kDemoSize{800, 600};
// The moment of the first character's animation the demo frame shows, seconds.
constexpr double kDemoTime = 0.8;

int run(const ParsedArgs& args, std::ostream& out, std::ostream& err) {
  const auto path = args.get("out");
  return render_demo(path ? std::filesystem::path(*path) : default_demo_path(), out, err);
}

}  // namespace

std::filesystem::path default_demo_path() {
  std::error_code ec;
  std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
  if (ec) dir = ".";
  return dir / "marionette-demo.png";
}

int render_demo(const std::filesystem::path& path, std::ostream& out, std::ostream& err) {
  Result<ParsedArgs> no_args = parse_args({}, session_options(false), "demo");
  Result<PosingSession> session = no_args ? session_from_args(*no_args, kDemoSize)
                                          : Result<PosingSession>(make_error(no_args.error()));
  if (!session) {
    err << "marionette demo: " << session.error() << '\n';
    return kExitFailure;
  }
  session->set_animation_time(kDemoTime);
  Result<std::unique_ptr<headless::OffscreenRenderer>> renderer =
      headless::OffscreenRenderer::create(session->viewport());
  if (!renderer) {
    err << "marionette demo: " << renderer.error() << '\n';
    return kExitFailure;
  }
  Result<render::Image> image = (*renderer)->render(*session, /*ui=*/false);
  if (!image) {
    err << "marionette demo: " << image.error() << '\n';
    return kExitFailure;
  }
  Result<void> written = render::write_png(*image, path);
  if (!written) {
    err << "marionette demo: " << written.error() << '\n';
    return kExitFailure;
  }
  out << "marionette: demo frame of '" << session->skeleton().name() << "' written to "
      << std::filesystem::absolute(path).string() << '\n';
  return kExitOk;
}

Command demo_command() {
  return {
      "demo",
      "render the demo without a window (for now one PNG of the first character)",
      "marionette demo [--out FILE]",
      "Renders the demo offscreen (OSMesa): for now a single frame of the character on\n"
      "number key 1, playing its animation. This is what 'marionette' does without a display.",
      {{"out", "FILE", "the PNG to write (default: marionette-demo.png in the temp directory)"}},
      run};
}

}  // namespace marionette::cli
