// marionette window (the default command): the posing window. GLFW feeds keyboard and mouse
// events to a PosingSession, which the renderer and the panel draw every frame.
#define GLFW_INCLUDE_NONE  // GL comes from glad (gl.hpp)
#include <GLFW/glfw3.h>
#include <imgui_impl_glfw.h>

#include <chrono>
#include <cstdlib>
#include <future>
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
#include "marionette/media/video_encoder.hpp"
#include "marionette/render/framebuffer.hpp"
#include "marionette/render/gl_status.hpp"
#include "marionette/render/imgui_setup.hpp"
#include "marionette/render/renderer.hpp"
#include "marionette/ui/panel.hpp"
#include "marionette/ui/scene_of.hpp"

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
// While recording (V) every frame advances the session by this much, so the frames make a video
// of this rate however long each takes to draw and write, frames per second.
constexpr int kRecordingFps = 30;

// Where autosaves go: $XDG_STATE_HOME/marionette, else ~/.local/state/marionette, else none.
std::filesystem::path default_autosave_dir() {
  const char* state = std::getenv("XDG_STATE_HOME");
  if (state && *state) return std::filesystem::path(state) / "marionette";
  const char* home = std::getenv("HOME");
  if (home && *home) return std::filesystem::path(home) / ".local" / "state" / "marionette";
  return {};
}

// V's output: an MP4 through ffmpeg when it is installed, else numbered PNG frames.
class WindowRecorder {
 public:
  // Called every frame after the scene is drawn (before the panel: the video shows the scene).
  void frame(PosingSession& session, int width, int height) {
    poll(session);
    if (!session.recording()) {
      finish(session);
      return;
    }
    if (!started_) start(session, width, height);
    if (!session.recording()) return;
    const media::Image image = render::read_framebuffer(width, height);
    if (video_) {
      // the video keeps its first size: a resized window's frames are cropped or padded
      std::vector<std::uint8_t>& rgb = scratch_;
      rgb.assign(static_cast<std::size_t>(video_width_) * video_height_ * 3, 0);
      const int w = std::min(video_width_, image.width), h = std::min(video_height_, image.height);
      for (int y = 0; y < h; ++y)
        std::copy_n(image.rgb.data() + static_cast<std::size_t>(y) * image.width * 3, w * 3,
                    rgb.data() + static_cast<std::size_t>(y) * video_width_ * 3);
      Result<void> added = video_->add_frame(rgb);
      if (!added) {
        video_.reset();
        session.recording_failed(added.error());
        started_ = false;
        return;
      }
      session.next_frame_path();  // counts the frame
      return;
    }
    Result<void> written = media::write_png(image, session.next_frame_path());
    if (!written) {
      session.recording_failed(written.error());
      started_ = false;
    }
  }

  // Ends a recording (V again, or the window closing). ffmpeg encodes the last frames and the
  // video moves to its final name in the background, so the window does not stall meanwhile;
  // poll() reports the outcome when it is there.
  void finish(PosingSession& session) {
    if (!started_) return;
    started_ = false;
    if (!video_) {
      if (session.recording()) session.toggle_recording();
      return;
    }
    if (session.recording()) session.toggle_recording();
    wait(session);  // one finishing at a time
    finishing_path_ = video_->path();
    finishing_frames_ = video_->frames();
    finishing_ =
        std::async(std::launch::async, [video = std::move(video_)] { return video->finish(); });
  }

  // Reports a finished video in the panel; with `block`, waits for it first.
  void poll(PosingSession& session, bool block = false) {
    if (!finishing_.valid()) return;
    if (!block && finishing_.wait_for(std::chrono::seconds(0)) != std::future_status::ready) return;
    const Result<void> done = finishing_.get();
    if (!done)
      session.recording_failed(done.error());
    else
      session.set_info("recorded " + std::to_string(finishing_frames_) + " frames to " +
                       finishing_path_.string());
  }
  void wait(PosingSession& session) { poll(session, /*block=*/true); }

 private:
  void start(PosingSession& session, int width, int height) {
    started_ = true;
    if (!program_on_path("ffmpeg")) {
      session.set_info("recording PNG frames to " + session.recording_dir().string() +
                       " (no ffmpeg for an MP4)");
      return;
    }
    VideoSettings settings;
    settings.width = std::max(VideoEncoder::kMinSide, width & ~1);  // yuv420p: even sides
    settings.height = std::max(VideoEncoder::kMinSide, height & ~1);
    settings.fps = kRecordingFps;
    const std::filesystem::path path = session.recording_dir() / "recording.mp4";
    Result<std::unique_ptr<VideoEncoder>> opened = VideoEncoder::open(path, settings);
    if (!opened) {
      session.set_info("recording PNG frames (no MP4: " + opened.error() + ")");
      return;
    }
    video_ = std::move(opened).value();
    video_width_ = settings.width;
    video_height_ = settings.height;
    session.set_info("recording " + path.string() + " (V stops)");
  }

  bool started_ = false;
  std::unique_ptr<VideoEncoder> video_;
  int video_width_ = 0, video_height_ = 0;
  std::future<Result<void>> finishing_;  // the last video's finish(), in the background
  std::filesystem::path finishing_path_;
  int finishing_frames_ = 0;
  std::vector<std::uint8_t> scratch_;
};

// What the GLFW callbacks reach through the window's user pointer.
struct WindowState {
  PosingSession* session = nullptr;
  GLFWwindow* window = nullptr;
  Vec2 cursor{0.0};  // framebuffer pixels

  // cursor position in framebuffer pixels (they differ from screen pixels on HiDPI displays)
  Vec2 to_pixels(double x, double y) const {
    int ww = 1, wh = 1, fw = 1, fh = 1;
    glfwGetWindowSize(window, &ww, &wh);
    glfwGetFramebufferSize(window, &fw, &fh);
    return {x * fw / std::max(ww, 1), y * fh / std::max(wh, 1)};
  }
};

WindowState& state_of(GLFWwindow* w) {
  return *static_cast<WindowState*>(glfwGetWindowUserPointer(w));
}

std::string window_title(const PosingSession& session) {
  return "Marionette - " + session.skeleton().name();
}

void on_key(GLFWwindow* w, int key, int, int action, int mods) {
  if (action == GLFW_RELEASE || ImGui::GetIO().WantCaptureKeyboard) return;
  WindowState& s = state_of(w);
  PosingSession& session = *s.session;
  // held arrows repeat; every other key acts once per press
  switch (key) {
    case GLFW_KEY_LEFT:
      session.steer(+1);
      return;
    case GLFW_KEY_RIGHT:
      session.steer(-1);
      return;
    case GLFW_KEY_UP:
      session.change_speed(+1);
      return;
    case GLFW_KEY_DOWN:
      session.change_speed(-1);
      return;
    default:
      break;
  }
  if (action != GLFW_PRESS) return;
  if ((mods & GLFW_MOD_CONTROL) != 0) {
    // Ctrl: the clip file and undo; no plain key acts with Ctrl held
    const bool shift = (mods & GLFW_MOD_SHIFT) != 0;
    Result<void> done;
    if (key == GLFW_KEY_S)
      done = session.save_clip();
    else if (key == GLFW_KEY_O)
      done = session.load_clip();
    else if (key == GLFW_KEY_Z && !shift)
      session.undo();
    else if ((key == GLFW_KEY_Z && shift) || key == GLFW_KEY_Y)
      session.redo();
    (void)done;  // the panel shows how it went
    return;
  }
  if (key == GLFW_KEY_K) {
    session.store_key();
  } else if (key == GLFW_KEY_P) {
    session.toggle_playback();
  } else if (key == GLFW_KEY_V) {
    session.toggle_recording();
  } else if (key == GLFW_KEY_B) {
    session.toggle_balance();
  } else if (key == GLFW_KEY_G) {
    Result<void> walking = session.toggle_walking();
    (void)walking;  // the status line says why not
  } else if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) {
    if (session.select_bundled(key - GLFW_KEY_0))
      glfwSetWindowTitle(w, window_title(session).c_str());
  } else if (key >= GLFW_KEY_KP_1 && key <= GLFW_KEY_KP_9) {
    if (session.select_bundled(key - GLFW_KEY_KP_0))
      glfwSetWindowTitle(w, window_title(session).c_str());
  } else if (key == GLFW_KEY_SPACE) {
    session.toggle_mode();
  } else if (key == GLFW_KEY_R) {
    session.reset_pose();
  } else if (key == GLFW_KEY_C) {
    session.clear_pins();
  } else if (key == GLFW_KEY_S) {
    session.toggle_skin();  // the status line says why not, if the character has no skin
  } else if (key == GLFW_KEY_H) {
    session.toggle_help();
  } else if (key == GLFW_KEY_ESCAPE) {
    glfwSetWindowShouldClose(w, GLFW_TRUE);
  }
}

void on_mouse_button(GLFWwindow* w, int button, int action, int mods) {
  WindowState& s = state_of(w);
  MouseButton b;
  if (button == GLFW_MOUSE_BUTTON_LEFT)
    b = MouseButton::kLeft;
  else if (button == GLFW_MOUSE_BUTTON_RIGHT)
    b = MouseButton::kRight;
  else if (button == GLFW_MOUSE_BUTTON_MIDDLE)
    b = MouseButton::kMiddle;
  else
    return;
  double x = 0, y = 0;
  glfwGetCursorPos(w, &x, &y);
  s.cursor = s.to_pixels(x, y);
  if (action == GLFW_PRESS) {
    if (!ImGui::GetIO().WantCaptureMouse)
      s.session->mouse_down(b, s.cursor, (mods & GLFW_MOD_SHIFT) != 0);
  } else if (action == GLFW_RELEASE) {
    s.session->mouse_up(b, s.cursor);  // always: a gesture never stays stuck
  }
}

void on_cursor_pos(GLFWwindow* w, double x, double y) {
  WindowState& s = state_of(w);
  s.cursor = s.to_pixels(x, y);
  s.session->mouse_move(s.cursor);
}

void on_cursor_enter(GLFWwindow* w, int entered) {
  if (!entered) state_of(w).session->mouse_leave();
}

void on_scroll(GLFWwindow* w, double, double dy) {
  if (!ImGui::GetIO().WantCaptureMouse) state_of(w).session->scroll(dy);
}

void write_state(const std::string& path, const PosingSession& session,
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
  Result<void> written = write_file_atomic(path, j.str() + "\n");
  if (!written) err << "marionette: " << written.error() << '\n';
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
          << PosingSession::kMaxKeyStep << "], got " << quoted(*step) << '\n';
      return kExitBadInput;
    }
    session.set_key_step(*v);
  }
  double autosave_seconds = PosingSession::kDefaultAutosaveSeconds;
  if (const auto every = args.get("autosave-seconds")) {
    const auto v = parse_number(*every);
    if (!v || !(*v > 0.0)) {
      err << "marionette: --autosave-seconds: expected a positive number, got " << quoted(*every)
          << '\n';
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
    if (!v || *v == 0) {
      err << "marionette: --frames: expected a positive whole number, got '" << *n << "'\n";
      return kExitBadInput;
    }
    frame_limit = *v;
  }
  double max_fps = kMaxFramesPerSecond;
  if (const auto fps = args.get("max-fps")) {
    const auto v = parse_number(*fps);
    if (!v || !(*v >= 0.0 && *v <= kMaxFpsLimit)) {
      err << "marionette: --max-fps: expected frames per second in [0, " << kMaxFpsLimit
          << "] (0: no limit), got " << quoted(*fps) << '\n';
      return kExitBadInput;
    }
    max_fps = *v;
  }

  Result<std::unique_ptr<app::GlfwWindow>> opened =
      app::GlfwWindow::open(session.viewport(), window_title(session));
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
  WindowState state{&session, w, {}};
  glfwSetWindowUserPointer(w, &state);
  glfwSetKeyCallback(w, on_key);
  glfwSetMouseButtonCallback(w, on_mouse_button);
  glfwSetCursorPosCallback(w, on_cursor_pos);
  glfwSetCursorEnterCallback(w, on_cursor_enter);
  glfwSetScrollCallback(w, on_scroll);
  ImGuiContext* imgui = render::create_imgui_context();
  ImGui_ImplGlfw_InitForOpenGL(w, true);
  if (!render::init_imgui_gl()) {
    err << "marionette: Dear ImGui: the OpenGL 3 backend failed\n";
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext(imgui);
    return kExitFailure;
  }

  app::FrameStats stats;
  WindowRecorder recorder;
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
    session.update(session.recording() ? 1.0 / kRecordingFps : now - last);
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
  if (const auto path = args.get("state-out"))
    write_state(*path, session, stats, window->renderer_name(), renderer->samples(), err);
  int status = kExitOk;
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
  options.push_back({"frames", "N", "quit by itself after N frames (for tests and timing)"});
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
  return {"window",
          "open the posing window (the default without a command)",
          "marionette [window] [--model FILE] [--state-out FILE] [options]",
          "Opens the posing window on a character (default: the one on number key 1).\n"
          "Keys: 1-9 characters, Space forward/inverse kinematics, R reset pose, C clear pins,\n"
          "K store the pose as a key at the playhead, P play/pause the clip, Ctrl+S / Ctrl+O\n"
          "save / load the clip, Ctrl+Z undo, Ctrl+Shift+Z (or Ctrl+Y) redo, V record frames\n"
          "(an MP4 with ffmpeg, else PNGs), B balance, G walk (bug, humanoid), arrows steer and\n"
          "change speed, H help, Esc quit. Mouse: right-drag (or drag on empty space) orbits,\n"
          "middle- or Shift-drag pans, the wheel zooms; in inverse-kinematics mode a click on the\n"
          "body pins it and a drag moves the pin's target, a click on a pin removes it. The\n"
          "panel's timeline selects, moves, re-poses and deletes keys; the clip is autosaved\n"
          "every minute and recovered on the next start. S shows the skinned mesh (linear blend\n"
          "skinning) instead of the rigid links; presses then pick and pin the skin.",
          options,
          run};
}

}  // namespace marionette::cli
