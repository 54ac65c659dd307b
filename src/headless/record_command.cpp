// marionette record: a demo script or a clip rendered offscreen to PNG frames and/or an MP4.
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "marionette/commandline/cli_values.hpp"
#include "marionette/commandline/command.hpp"
#include "marionette/commandline/session_args.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/headless/offscreen.hpp"
#include "marionette/headless/record.hpp"
#include "marionette/media/video_encoder.hpp"
#include "marionette/render/gl_status.hpp"
#include "marionette/session/demo_runner.hpp"
#include "marionette/session/demo_script.hpp"

namespace marionette::cli {
namespace {

const Viewport kDefaultSize{800, 600};
constexpr int kDefaultFps = 30;
// Plain progress lines (not a terminal): one per this share of the frames.
constexpr int kPlainProgressLines = 10;

// The progress line: in place on a terminal, a few plain lines otherwise.
class Progress {
 public:
  Progress(std::ostream& err, std::string command, int total)
      : err_(err),
        command_(std::move(command)),
        total_(total),
        tty_(&err == &std::cerr && ::isatty(STDERR_FILENO)),
        start_(std::chrono::steady_clock::now()) {}

  void frame_done(int done) {
    const bool plain_due = done == total_ || done % std::max(1, total_ / kPlainProgressLines) == 0;
    if (!tty_ && !plain_due) return;
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double fps = elapsed > 0.0 ? done / elapsed : 0.0;
    const double eta = fps > 0.0 ? (total_ - done) / fps : 0.0;
    std::ostringstream line;
    line << "marionette " << command_ << ": frame " << done << "/" << total_ << ", " << std::fixed
         << std::setprecision(1) << fps << " fps, ETA " << std::setprecision(0) << eta << " s";
    if (tty_) {
      err_ << '\r' << line.str() << "\x1b[K" << std::flush;
      open_ = done < total_;
      if (!open_) err_ << '\n';
    } else {
      err_ << line.str() << '\n';
    }
  }
  // ends an in-place line before another message
  void interrupt() {
    if (open_) err_ << '\n';
    open_ = false;
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }

 private:
  std::ostream& err_;
  std::string command_;
  int total_;
  bool tty_;
  bool open_ = false;
  std::chrono::steady_clock::time_point start_;
};

int run(const ParsedArgs& args, std::ostream& out, std::ostream& err) {
  const std::string prefix = "marionette record: ";
  const auto bad = [&](const std::string& what) {
    err << prefix << what << '\n';
    return kExitBadInput;
  };
  RecordJob job;
  if (args.has("demo") == args.has("clip"))
    return bad(
        "expected exactly one of --demo NAME|FILE and --clip FILE (see 'marionette record "
        "--help')");
  if (!args.has("frames") && !args.has("video"))
    return bad("expected --video FILE and/or --frames DIR: nothing would be written");
  if (args.has("clip") && !args.has("model"))
    return bad("--clip needs --model (the character the clip was made for)");
  if (const auto f = args.get("fps")) {
    const auto fps = parse_count(*f);
    if (!fps || *fps < 1 || *fps > VideoEncoder::kMaxFps)
      return bad("--fps: expected a whole number of frames per second from 1 to " +
                 std::to_string(VideoEncoder::kMaxFps) + ", got " + marionette::quoted(*f));
    job.fps = *fps;
  }
  if (const auto d = args.get("demo")) job.demo = demo_path_arg(*d);
  if (const auto c = args.get("clip")) job.clip = *c;
  if (const auto f = args.get("frames")) job.frames = *f;
  if (const auto v = args.get("video")) job.video = *v;
  job.ui = args.has("ui");

  Result<PosingSession> session = session_from_args(args, kDefaultSize);
  if (!session) return bad(session.error());
  if (job.video && (session->viewport().width % 2 != 0 || session->viewport().height % 2 != 0))
    return bad("--size: an H.264 video needs even sides, got " +
               std::to_string(session->viewport().width) + "x" +
               std::to_string(session->viewport().height));
  return record(job, *session, out, err);
}

}  // namespace

std::string frame_file_name(int frame_number) {
  char name[32];
  std::snprintf(name, sizeof name, "frame_%06d.png", frame_number);
  return name;
}

std::filesystem::path bundled_demos_dir() {
  // like the bundled models: next to the build tree first, then the source tree
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    for (const auto& candidate :
         {exe.parent_path() / "demos", exe.parent_path().parent_path() / "demos"})
      if (std::filesystem::is_directory(candidate, ec)) return candidate;
  }
  return MARIONETTE_DEMOS_DIR;
}

std::filesystem::path demo_path_arg(const std::string& value) {
  const std::filesystem::path path = value;
  if (value.find('/') == std::string::npos && !path.has_extension()) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) return bundled_demos_dir() / (value + ".demo");
  }
  return path;
}

int record(const RecordJob& job, PosingSession& session, std::ostream& out, std::ostream& err) {
  const std::string prefix = "marionette " + job.command + ": ";

  // what to play: a script, or a clip scrubbed frame by frame
  std::optional<DemoRunner> runner;
  double clip_start = 0.0;
  int frame_count = 1;
  if (job.demo) {
    Result<DemoScript> script = load_demo_script(*job.demo);
    if (!script) {
      err << prefix << script.error() << '\n';
      return kExitBadInput;
    }
    Result<DemoRunner> made = DemoRunner::create(*script, session, {job.fps, bundled_models_dir()});
    if (!made) {
      err << prefix << made.error() << '\n';
      return kExitBadInput;
    }
    runner.emplace(std::move(made).value());
    frame_count = runner->frame_count();
  } else if (job.clip) {
    session.set_clip_path(*job.clip);
    Result<void> loaded = session.load_clip();
    if (!loaded) {
      err << prefix << loaded.error() << '\n';
      return kExitBadInput;
    }
    if (session.clip().keys.empty()) {
      err << prefix << job.clip->string() << ": the clip has no keys\n";
      return kExitBadInput;
    }
    // as long as a demo script may be: the frame count stays bounded
    if (!(session.clip().duration() <= kMaxDemoSeconds)) {
      err << prefix << job.clip->string() << ": the clip spans "
          << format_number(session.clip().duration()) << " s; a recording lasts at most "
          << format_number(kMaxDemoSeconds) << " s\n";
      return kExitBadInput;
    }
    clip_start = session.clip().start_time();
    frame_count = 1 + static_cast<int>(std::lround(session.clip().duration() * job.fps));
  }

  // where the frames go
  if (job.frames) {
    std::error_code ec;
    std::filesystem::create_directories(*job.frames, ec);
    if (ec || !std::filesystem::is_directory(*job.frames, ec)) {
      err << prefix << job.frames->string() << ": cannot make the frames folder ("
          << (ec ? ec.message() : "not a folder") << ")\n";
      return kExitFailure;
    }
  }
  Result<std::unique_ptr<headless::OffscreenRenderer>> renderer =
      headless::OffscreenRenderer::create(session.viewport());
  if (!renderer) {
    err << prefix << renderer.error() << '\n';
    return kExitFailure;
  }
  std::unique_ptr<VideoEncoder> encoder;
  std::string video_error;
  if (job.video) {
    VideoSettings settings;
    settings.width = session.viewport().width;
    settings.height = session.viewport().height;
    settings.fps = job.fps;
    Result<std::unique_ptr<VideoEncoder>> opened = VideoEncoder::open(*job.video, settings);
    if (!opened) {
      video_error = opened.error();
      if (!job.frames) {
        err << prefix << video_error << '\n';
        return kExitFailure;
      }
    } else {
      encoder = std::move(opened).value();
    }
  }

  // play, render, write
  Progress progress(err, job.command, frame_count);
  for (int k = 0; k < frame_count; ++k) {
    if (runner) {
      Result<void> stepped = runner->advance();
      if (!stepped) {
        progress.interrupt();
        err << prefix << stepped.error() << '\n';
        return kExitBadInput;
      }
    } else {
      session.set_playhead(clip_start + static_cast<double>(k) / job.fps);
    }
    Result<media::Image> image = (*renderer)->render(session, job.ui);
    if (!image) {
      progress.interrupt();
      err << prefix << image.error() << '\n';
      return kExitFailure;
    }
    if (job.frames) {
      Result<void> written = media::write_png(*image, *job.frames / frame_file_name(k + 1));
      if (!written) {
        progress.interrupt();
        err << prefix << written.error() << '\n';
        return kExitFailure;
      }
    }
    if (encoder) {
      Result<void> sent = encoder->add_frame(image->rgb);
      if (!sent) {
        video_error = sent.error();
        encoder.reset();  // removes the partial video
        if (!job.frames) {
          progress.interrupt();
          err << prefix << video_error << '\n';
          return kExitFailure;
        }
      }
    }
    progress.frame_done(k + 1);
  }
  if (encoder) {
    Result<void> finished = encoder->finish();
    if (!finished) video_error = finished.error();
  }
  if (render::gl_error_count() > 0) {
    err << prefix << render::gl_error_count() << " OpenGL error(s), see above\n";
    return kExitFailure;
  }

  const double seconds = static_cast<double>(frame_count) / job.fps;
  const std::string size =
      std::to_string(session.viewport().width) + "x" + std::to_string(session.viewport().height);
  if (job.frames)
    out << "wrote " << frame_count << " frames (" << size << ") to "
        << std::filesystem::absolute(*job.frames).string() << '\n';
  if (!video_error.empty()) {
    err << prefix << video_error << (job.frames ? " (the PNG frames were written)" : "") << '\n';
    return kExitFailure;
  }
  if (job.video) {
    std::ostringstream line;
    line << "wrote " << std::filesystem::absolute(*job.video).string() << " (" << size
         << ", H.264, " << frame_count << " frames at " << job.fps << " fps, " << std::fixed
         << std::setprecision(2) << seconds << " s)";
    out << line.str() << '\n';
  }
  return kExitOk;
}

Command record_command() {
  std::vector<OptionSpec> options = session_options(/*model_required=*/false);
  options.push_back(
      {"demo", "NAME|FILE", "a demo script (docs/demos.md): a name in demos/ or a file"});
  options.push_back({"clip", "FILE",
                     "a .clip to play on --model instead (docs/clips.md; at most " +
                         format_number(kMaxDemoSeconds) + " s long, as a script)"});
  options.push_back({"fps", "N", "frames per second (default 30)"});
  options.push_back({"frames", "DIR", "write frame_000001.png, ... into DIR"});
  options.push_back({"video", "FILE", "write an H.264 MP4 (needs ffmpeg on PATH)"});
  options.push_back({"ui", "", "draw the window's panel too"});
  return {"record",
          "render a demo script or a clip without a window to PNG frames and/or an MP4",
          "marionette record [--model FILE] (--demo NAME|FILE | --clip CLIP) [--size 800x600]\n"
          "                         [--fps 30] [--frames DIR] [--video out.mp4]",
          "Plays a demo script (timed actions driving the posing session as the mouse and keys\n"
          "would; docs/demos.md) or a clip (a keyframed motion of --model; docs/clips.md) at a\n"
          "fixed time step, renders every frame offscreen (OSMesa) as the posing window draws it,\n"
          "and writes numbered PNG frames (--frames) and/or an H.264 MP4 (--video, by piping the\n"
          "frames to ffmpeg). At least one of --frames and --video is needed. Frame k shows time\n"
          "k/fps, so the same script gives the same frames every run. The video is written under\n"
          "a temporary name and renamed when ffmpeg has finished: the final name never holds a\n"
          "partial file. If ffmpeg is missing or fails, the PNG frames are still written and the\n"
          "exit status is 1. Bad input (a script or clip error, file:line) exits with 2.\n"
          "Ctrl+C (or SIGTERM) stops ffmpeg and removes the unfinished video.\n"
          "The session options (--model, --camera, --mode, ...) set the state before the script\n"
          "starts; a script usually chooses its own models.",
          options,
          run};
}

}  // namespace marionette::cli
