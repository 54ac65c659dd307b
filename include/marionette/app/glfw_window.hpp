// The GLFW window and its OpenGL 3.3 core context, with glad loaded for it. Context creation for
// the windowed path lives here and nowhere else.
#pragma once

#include <memory>
#include <string>

#include "marionette/numerics/result.hpp"
#include "marionette/view/camera.hpp"

struct GLFWwindow;

namespace marionette::app {

class GlfwWindow {
 public:
  // Initialises GLFW, opens a resizable window of `size` screen pixels, makes its context current
  // and loads the GL functions. One line of error if any of that fails.
  static Result<std::unique_ptr<GlfwWindow>> open(const Viewport& size, const std::string& title);
  ~GlfwWindow();  // destroys the window and terminates GLFW
  GlfwWindow(const GlfwWindow&) = delete;
  GlfwWindow& operator=(const GlfwWindow&) = delete;

  GLFWwindow* handle() const { return window_; }
  // GL_RENDERER of the context.
  const std::string& renderer_name() const { return renderer_; }

 private:
  GlfwWindow() = default;
  GLFWwindow* window_ = nullptr;
  std::string renderer_;
};

// Whether a window can open here (a display GLFW can reach); if not, `why` says so in a few words.
// When it can, GLFW is left initialised for GlfwWindow::open (whose destructor terminates it).
bool display_available(std::string& why);

}  // namespace marionette::app
