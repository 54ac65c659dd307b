// marionette window (the default command): the posing window. GLFW feeds keyboard and mouse
// events to a PosingSession, which the renderer and the panel draw every frame.
#define GLFW_INCLUDE_NONE  // GL comes from glad (gl.hpp)
#include <GLFW/glfw3.h>
#include <imgui_impl_glfw.h>

#include <chrono>
#include <optional>
#include <ostream>
#include <thread>

#include "command.hpp"
#include "frame_stats.hpp"
#include "gl.hpp"
#include "glfw_window.hpp"
#include "image.hpp"
#include "imgui_setup.hpp"
#include "marionette/file_io.hpp"
#include "marionette/json_writer.hpp"
#include "marionette/text.hpp"
#include "panel.hpp"
#include "renderer.hpp"
#include "session_args.hpp"

namespace marionette::cli {

bool window_available(std::string& why) {
  return app::display_available(why);
}

namespace {

const Viewport kDefaultSize{800, 600};
// The loop sleeps so as not to draw more often than this when swapping does not wait for the
// display (as under Xvfb), frames per second.
constexpr double kMaxFramesPerSecond = 60.0;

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

void on_key(GLFWwindow* w, int key, int, int action, int) {
  if (action != GLFW_PRESS || ImGui::GetIO().WantCaptureKeyboard) return;
  WindowState& s = state_of(w);
  PosingSession& session = *s.session;
  if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) {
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
  j.key("p95").value(f.p95_ms).key("max").value(f.max_ms).key("fps").value(f.fps).end_object();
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
  int frame_limit = 0;  // 0: until the user quits
  if (const auto n = args.get("frames")) {
    const auto v = parse_count(*n);
    if (!v || *v == 0) {
      err << "marionette: --frames: expected a positive whole number, got '" << *n << "'\n";
      return kExitBadInput;
    }
    frame_limit = *v;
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
  std::optional<render::Image> last_frame;
  const std::optional<std::string> screenshot = args.get("screenshot-out");
  double last = glfwGetTime();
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
      continue;
    }
    session.set_viewport({fw, fh});
    const double now = glfwGetTime();
    session.update(now - last);
    last = now;

    // draw: the scene, then the panel over it
    renderer->draw(render::scene_of(session), 0);
    render::new_imgui_gl_frame();
    ImGui_ImplGlfw_NewFrame();
    ImGui::NewFrame();
    render::build_panel(session, {stats.frames() > 0, stats.recent_work_ms(), stats.recent_fps()});
    ImGui::Render();
    render::draw_imgui_gl();
    if (screenshot && glfwWindowShouldClose(w)) last_frame = render::read_framebuffer(fw, fh);
    glfwSwapBuffers(w);

    const double end = glfwGetTime();
    stats.add(end - start, start);
    const double wait = 1.0 / kMaxFramesPerSecond - (end - start);
    if (wait > 0.0) std::this_thread::sleep_for(std::chrono::duration<double>(wait));
  }

  if (const auto path = args.get("state-out"))
    write_state(*path, session, stats, window->renderer_name(), renderer->samples(), err);
  int status = kExitOk;
  if (screenshot && last_frame) {
    Result<void> written = render::write_png(*last_frame, *screenshot);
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
  return {"window",
          "open the posing window (the default without a command)",
          "marionette [window] [--model FILE] [--state-out FILE] [options]",
          "Opens the posing window on a character (default: the one on number key 1).\n"
          "Keys: 1-9 characters, Space forward/inverse kinematics, R reset pose, C clear pins,\n"
          "H help, Esc quit. Mouse: right-drag (or drag on empty space) orbits, middle- or\n"
          "Shift-drag pans, the wheel zooms; in inverse-kinematics mode a click on the body pins\n"
          "it and a drag moves the pin's target, a click on a pin removes it.",
          options,
          run};
}

}  // namespace marionette::cli
