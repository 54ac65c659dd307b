// marionette window (the default command): the posing window. GLFW feeds keyboard and mouse
// events to a PosingSession (window_input.cpp), which the renderer and the panel draw every frame;
// V records the scene (window_recorder.cpp). Here: the command's options, the window and its
// context, and the main loop.
#define GLFW_INCLUDE_NONE  // GL comes from glad (gl.hpp)
#include <GLFW/glfw3.h>
#include <imgui_impl_glfw.h>

#include <chrono>
#include <cstdlib>
#include <memory>
#include <optional>
#include <ostream>
#include <thread>

#include "marionette/app/frame_schedule.hpp"
#include "marionette/app/frame_stats.hpp"
#include "marionette/app/glfw_window.hpp"
#include "marionette/commandline/command.hpp"
#include "marionette/commandline/session_args.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/formats/json_writer.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/media/image.hpp"
#include "marionette/render/framebuffer.hpp"
#include "marionette/render/gl_status.hpp"
#include "marionette/render/imgui_setup.hpp"
#include "marionette/render/renderer.hpp"
#include "marionette/ui/panel.hpp"
#include "marionette/ui/scene_of.hpp"
#include "window_input.hpp"
#include "window_recorder.hpp"

namespace marionette::cli {

bool window_available(std::string& why) {
  return app::display_available(why);
}

namespace {

const Viewport kDefaultSize{800, 600};
// The loop sleeps so as not to draw more often than this when swapping does not wait for the
// display (as under Xvfb), frames per second (--max-fps changes it; 0 draws as fast as it can).
constexpr double kMaxFramesPerSecond = 60.0;
constexpr double kMaxFpsLimit = 1000.0;
// The most --frames a run may be given (over 4 hours at 60 frames per second).
constexpr int kMaxFrameLimit = 1000000;

// Where autosaves go: $XDG_STATE_HOME/marionette, else ~/.local/state/marionette, else none.
std::filesystem::path default_autosave_dir() {
  const char* state = std::getenv("XDG_STATE_HOME");
  if (state && *state) return std::filesystem::path(state) / "marionette";
  const char* home = std::getenv("HOME");
  if (home && *home) return std::filesystem::path(home) / ".local" / "state" / "marionette";
  return {};
}

// The --state-out file: the session's state, the frame times and the renderer, as JSON; false
// (after one line on err) when it cannot be written.
bool write_state(const std::string& path, const PosingSession& session,
                 const app::FrameStats& stats, const std::string& renderer, int samples,
                 std::ostream& err) {
  JsonWriter j;
  j.begin_object();
  write_session_state(j, session);
  const app::FrameStats::Summary f = stats.summary();
  j.key("frames").value(stats.frames());
  j.key("frame_ms").begin_object();
  j.key("frames").value(f.frames).key("mean").value(f.mean_ms).key("median").value(f.median_ms);
  j.key("p95").value(f.p95_ms).key("max").value(f.max_ms).key("fps").value(f.fps);
  j.key("mean_update").value(f.mean_update_ms).key("mean_draw").value(f.mean_draw_ms);
  j.key("worst_second_frames").value(f.worst_second_frames).end_object();
  j.key("renderer").value(renderer).key("samples").value(samples);
  j.key("gl_errors").value(render::gl_error_count());
  j.end_object();
  Result<std::string> text = j.text();
  Result<void> written = text ? write_file_atomic(path, *text + "\n") : make_error(text.error());
  if (!written) err << "marionette: " << written.error() << '\n';
  return written.ok();
}

int run(const ParsedArgs& args, std::ostream&, std::ostream& err) {
  Result<PosingSession> created = session_from_args(args, kDefaultSize);
  if (!created) {
    err << "marionette: " << created.error() << '\n';
    return kExitBadInput;
  }
  PosingSession session = std::move(created).value();
  // the animator's files: the clip, the autosave, recordings
  if (const auto clip = args.get("clip")) {
    session.set_clip_path(*clip);
    std::error_code ec;
    if (std::filesystem::exists(*clip, ec)) {
      Result<void> loaded = session.load_clip();
      if (!loaded) {
        err << "marionette: " << loaded.error() << '\n';
        return kExitBadInput;
      }
    }
  }
  if (const auto step = args.get("key-step")) {
    const auto v = parse_number(*step);
    if (!v || !(*v >= PosingSession::kMinKeyStep && *v <= PosingSession::kMaxKeyStep)) {
      err << "marionette: --key-step: expected seconds in [" << PosingSession::kMinKeyStep << ", "
          << PosingSession::kMaxKeyStep << "], got " << marionette::quoted(*step) << '\n';
      return kExitBadInput;
    }
    session.set_key_step(*v);
  }
  double autosave_seconds = PosingSession::kDefaultAutosaveSeconds;
  if (const auto every = args.get("autosave-seconds")) {
    const auto v = parse_number(*every);
    if (!v || !(*v > 0.0) || !within_file_range(*v)) {
      err << "marionette: --autosave-seconds: expected a positive number " << kFileNumberRange
          << ", got " << marionette::quoted(*every) << '\n';
      return kExitBadInput;
    }
    autosave_seconds = *v;
  }
  const std::filesystem::path autosave_dir = args.get("autosave-dir")
                                                 ? std::filesystem::path(*args.get("autosave-dir"))
                                                 : default_autosave_dir();
  if (!autosave_dir.empty()) {
    session.set_autosave(autosave_dir, autosave_seconds);
    session.check_recovery();
  }
  if (const auto dir = args.get("record-dir")) session.set_recording_root(*dir);
  int frame_limit = 0;  // 0: until the user quits
  if (const auto n = args.get("frames")) {
    const auto v = parse_count(*n);
    if (!v || *v == 0 || *v > kMaxFrameLimit) {
      err << "marionette: --frames: expected a whole number from 1 to " << kMaxFrameLimit
          << ", got " << marionette::quoted(*n) << '\n';
      return kExitBadInput;
    }
    frame_limit = *v;
  }
  double max_fps = kMaxFramesPerSecond;
  if (const auto fps = args.get("max-fps")) {
    const auto v = parse_number(*fps);
    if (!v || !(*v >= 0.0 && *v <= kMaxFpsLimit)) {
      err << "marionette: --max-fps: expected frames per second in [0, " << kMaxFpsLimit
          << "] (0: no limit), got " << marionette::quoted(*fps) << '\n';
      return kExitBadInput;
    }
    max_fps = *v;
  }

  // the files written on exit can be written: found now, not after the session
  for (const char* option : {"state-out", "screenshot-out"})
    if (const auto path = args.get(option)) {
      Result<AtomicFile> probe = AtomicFile::create(*path);
      if (!probe) {
        err << "marionette: --" << option << ": " << probe.error() << '\n';
        return kExitFailure;
      }
    }

  Result<std::unique_ptr<app::GlfwWindow>> opened =
      app::GlfwWindow::open(session.viewport(), app::window_title(session));
  if (!opened) {
    err << "marionette: " << opened.error() << '\n';
    return kExitFailure;
  }
  std::unique_ptr<app::GlfwWindow> window = std::move(opened).value();
  GLFWwindow* w = window->handle();
  render::enable_gl_debug_output();
  Result<std::unique_ptr<render::Renderer>> made = render::Renderer::create();
  if (!made) {
    err << "marionette: " << made.error() << '\n';
    return kExitFailure;
  }
  std::unique_ptr<render::Renderer> renderer = std::move(made).value();

  // our callbacks first: Dear ImGui's GLFW backend chains to them
  app::WindowState state{&session, w, {}};
  app::install_input_callbacks(w, state);
  ImGuiContext* imgui = render::create_imgui_context();
  ImGui_ImplGlfw_InitForOpenGL(w, true);
  if (!render::init_imgui_gl()) {
    err << "marionette: Dear ImGui: the OpenGL 3 backend failed\n";
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(imgui);
    return kExitFailure;
  }

  app::FrameStats stats;
  app::WindowRecorder recorder;
  std::optional<media::Image> last_frame;
  const std::optional<std::string> screenshot = args.get("screenshot-out");
  double last = glfwGetTime();
  app::FrameSchedule schedule(max_fps, last);
  render::PanelStats shown;  // the figures in the panel, refreshed every kRefreshSeconds
  double shown_at = -1.0;
  for (int frame = 0; !glfwWindowShouldClose(w); ++frame) {
    const double start = glfwGetTime();

    // input
    glfwPollEvents();
    if (frame_limit > 0 && frame + 1 >= frame_limit) glfwSetWindowShouldClose(w, GLFW_TRUE);

    // update: animation or IK steps
    int fw = 0, fh = 0;
    glfwGetFramebufferSize(w, &fw, &fh);
    if (fw <= 0 || fh <= 0) {  // minimised
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      last = glfwGetTime();
      schedule.restart(last);
      continue;
    }
    session.set_viewport({fw, fh});
    const double now = glfwGetTime();
    session.update(session.recording() ? 1.0 / app::kRecordingFps : now - last);
    last = now;
    const double drawing = glfwGetTime();

    // draw: the panel built, the scene drawn (recorded while V is on), then the panel over it;
    // what the panel covers is not drawn twice, unless the scene is being recorded
    render::new_imgui_gl_frame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    if (stats.frames() > 0 && now - shown_at >= render::PanelStats::kRefreshSeconds) {
      shown = {true, stats.recent_work_ms(), stats.recent_update_ms(), stats.recent_draw_ms(),
               stats.recent_fps()};
      shown_at = now;
    }
    const render::PanelRect panel = render::build_panel(session, shown);
    ImGui::Render();
    render::Scene scene = render::scene_of(session);
    if (!session.recording()) scene.covered = render::panel_pixels(panel);
    renderer->draw(scene, 0);
    recorder.frame(session, fw, fh);
    render::draw_imgui_gl(panel);
    if (screenshot && glfwWindowShouldClose(w)) last_frame = render::read_framebuffer(fw, fh);
    glfwSwapBuffers(w);

    const double end = glfwGetTime();

    stats.add(end - start, start, drawing - now, end - drawing);

    if (const double wait = schedule.wait(end); wait > 0.0)
      std::this_thread::sleep_for(std::chrono::duration<double>(wait));
  }

  // nothing is lost on the way out: the recording is finished, the clip autosaved if unsaved
  recorder.finish(session);
  recorder.wait(session);
  if (session.clip_modified()) session.flush_autosave();
  int status = kExitOk;
  if (const auto path = args.get("state-out"))
    if (!write_state(*path, session, stats, window->renderer_name(), renderer->samples(), err))
      status = kExitFailure;
  if (screenshot && last_frame) {
    Result<void> written = media::write_png(*last_frame, *screenshot);
    if (!written) {
      err << "marionette: " << written.error() << '\n';
      status = kExitFailure;
    }
  }
  render::shutdown_imgui_gl();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext(imgui);
  renderer.reset();  // GL objects before the context
  return status;
}

}  // namespace

Command window_command() {
  std::vector<OptionSpec> options = session_options(/*model_required=*/false);
  options.push_back(
      {"state-out", "FILE",
       "on exit, write the state as JSON (mode, model, q, pins, camera, frame times)"});
  options.push_back({"screenshot-out", "FILE", "on exit, write the last frame shown as PNG"});
  options.push_back({"frames", "N",
                     "quit by itself after N frames (for tests and timing; at most " +
                         std::to_string(kMaxFrameLimit) + ")"});
  options.push_back({"max-fps", "N",
                     "draw at most N frames per second (default 60; 0: as fast as it can, to "
                     "see what the machine can do)"});
  options.push_back({"clip", "FILE",
                     "the clip Ctrl+S saves and Ctrl+O loads, loaded at start if it exists "
                     "(default: MODEL.clip in the working directory)"});
  options.push_back({"key-step", "SECONDS", "how far K moves the playhead on (default 1)"});
  options.push_back({"autosave-dir", "DIR",
                     "where the clip is autosaved and recovered from (default: "
                     "$XDG_STATE_HOME/marionette or ~/.local/state/marionette)"});
  options.push_back({"autosave-seconds", "S", "autosave interval (default 60)"});
  options.push_back({"record-dir", "DIR", "where V puts its recordings (default: .)"});
  return {
      "window",
      "open the posing window (the default without a command)",
      "marionette [window] [--model FILE] [--state-out FILE] [options]",
      "Opens the posing window on a character (default: the one on number key 1).\n"
      "Keys: 1-9 characters, Space forward/inverse kinematics, R reset pose, C clear pins,\n"
      "K store the pose as a key at the playhead, P play/pause the clip, Ctrl+S / Ctrl+O\n"
      "save / load the clip, Ctrl+Z undo, Ctrl+Shift+Z (or Ctrl+Y) redo, V record frames\n"
      "(an MP4 with ffmpeg, else PNGs), B balance, G walk (bug, humanoid), arrows steer and\n"
      "change speed, M / Shift+M mirror, Delete remove the selected pin, F frame, Tab hide\n"
      "the UI, H help, Esc quit. Mouse: right-drag (or drag on empty space) orbits, middle- or\n"
      "Shift-drag pans, the wheel zooms; a joint's ring selects the joint and a drag poses\n"
      "it; in inverse-kinematics mode a click on the body pins it and a drag moves the pin's\n"
      "target, a right-click on a pin removes it. The\n"
      "panel's timeline selects, moves, re-poses and deletes keys; the clip is autosaved\n"
      "every minute and recovered on the next start. S shows the skinned mesh (linear blend\n"
      "skinning) instead of the rigid links; presses then pick and pin the skin.",
      options,
      run};
}

}  // namespace marionette::cli
