#include "marionette/headless/demo.hpp"

#include <ostream>
#include <sstream>

#include "marionette/commandline/command.hpp"
#include "marionette/commandline/session_args.hpp"
#include "marionette/headless/record.hpp"

namespace marionette::cli {
namespace {

const Viewport kDemoSize{800, 600};
constexpr int kDemoFps = 30;
constexpr const char* kDemoScript = "highlight";

// --out, --size and --fps; the script is always the highlight demo
int render(const std::filesystem::path& path, const Viewport& size, int fps, std::ostream& out,
           std::ostream& err) {
  Result<ParsedArgs> no_args = parse_args({}, session_options(false), "demo");
  Result<PosingSession> session = no_args ? session_from_args(*no_args, size)
                                          : Result<PosingSession>(make_error(no_args.error()));
  if (!session) {
    err << "marionette demo: " << session.error() << '\n';
    return kExitFailure;
  }
  RecordJob job;
  job.command = "demo";
  job.demo = demo_path_arg(kDemoScript);
  job.fps = fps;
  job.video = path;
  std::ostringstream written;
  const int status = record(job, *session, written, err);
  if (status != kExitOk) return status;
  out << "marionette: demo video written to " << std::filesystem::absolute(path).string() << " ("
      << session->viewport().width << "x" << session->viewport().height << ", from "
      << job.demo->string() << ")\n";
  return kExitOk;
}

int run(const ParsedArgs& args, std::ostream& out, std::ostream& err) {
  Viewport size = kDemoSize;
  if (const auto s = args.get("size")) {
    Result<Viewport> v = parse_size(*s);
    if (!v || v->width % 2 != 0 || v->height % 2 != 0) {
      err << "marionette demo: "
          << (v ? "--size: an H.264 video needs even sides, got '" + *s + "'" : v.error()) << '\n';
      return kExitBadInput;
    }
    size = *v;
  }
  const auto path = args.get("out");
  return render(path ? std::filesystem::path(*path) : default_demo_path(), size, kDemoFps, out,
                err);
}

}  // namespace

std::filesystem::path default_demo_path() {
  std::error_code ec;
  std::filesystem::path dir = std::filesystem::temp_directory_path(ec);
  if (ec) dir = ".";
  return dir / "marionette-demo.mp4";
}

int render_demo(const std::filesystem::path& path, std::ostream& out, std::ostream& err) {
  return render(path, kDemoSize, kDemoFps, out, err);
}

Command demo_command() {
  return {"demo",
          "record the highlight demo to an MP4 without a window (the no-display default)",
          "marionette demo [--out FILE] [--size 800x600]",
          "Plays the highlight demo script (demos/highlight.demo: a chain dragged by its tip, a\n"
          "hand waving a finger, the bug walking, the humanoid walking and waving), renders it\n"
          "offscreen (OSMesa) to an H.264 MP4 with ffmpeg and prints where the video went. It is\n"
          "the same as 'marionette record --demo highlight --video FILE'. Without a display,\n"
          "'marionette' with no command does this too. Exit status 1 with one line if ffmpeg\n"
          "is missing or fails (nothing is left under --out).",
          {{"out", "FILE", "the MP4 to write (default: marionette-demo.mp4 in the temp directory)"},
           {"size", "WxH", "video size in pixels, even sides (default 800x600)"}},
          run};
}

}  // namespace marionette::cli
