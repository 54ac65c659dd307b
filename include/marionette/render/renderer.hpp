// The renderer: draws a posed character (lit primitives per link, floor grid and shadow, joint,
// pin and centre-of-mass markers) with OpenGL 3.3 core into whatever context is current.
//
// It knows nothing of windows: the GLFW window and the OSMesa context (`marionette render`, tests)
// make a context current, load glad, create a Renderer and call draw(). The scene is drawn into an
// internal multisampled framebuffer (MSAA, when the context offers it), then resolved and
// composed into the target framebuffer, so both paths run the same draw calls and produce the same
// pixels.
#pragma once

#include <memory>
#include <vector>

#include "marionette/kinematics/constraints.hpp"
#include "marionette/motion/skin.hpp"
#include "marionette/numerics/result.hpp"
#include "marionette/view/camera.hpp"

namespace marionette::render {

// What to draw: a pose of a skeleton seen through a camera.
// A rectangle of pixels, [x0, x1) x [y0, y1), GL's bottom-up pixels.
struct ScreenRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
};

struct Scene {
  const Skeleton* skeleton = nullptr;  // both must outlive the draw() call
  const Pose* pose = nullptr;
  OrbitCamera camera;
  Viewport viewport;
  std::vector<Pin> pins;  // drawn when show_pins
  bool show_pins = false;
  bool show_joints = true;
  bool show_com = false;
  std::vector<Vec3> support;  // the support polygon's corners on the floor (balance), in order
  int highlight_link = -1;    // lifted toward white (the link under the cursor), -1 for none
  int hot_pin = -1;           // drawn larger (hovered or being dragged), -1 for none
  int selected_pin = -1;      // drawn larger, its ring in the selection's colour
  int hot_joint = -1;         // a joint ring drawn larger (hovered), -1 for none
  // The selected joint: its ring in the selection's colour, its limit arcs drawn
  // (view/joint_gizmo.hpp); -1 for none. Joints at a limit are marked in any case.
  int selected_joint = -1;
  // When set (it must outlive draw()), the skin is drawn, deformed by the pose (linear blend
  // skinning in shaders/skin.vert), instead of the link shapes.
  const SkinMesh* skin = nullptr;
  // Painted over opaquely after draw() (the panel): draw() may leave it as it was. On a software
  // rasteriser the full-screen passes pay for every pixel they fill.
  ScreenRect covered;
};

class Renderer {
 public:
  // Multisample count asked for: exactly this many (shaders/composite.frag resolves 4), or none
  // if the context cannot give them.
  static constexpr int kWantedSamples = 4;

  // Needs a current OpenGL 3.3+ core context with glad loaded. Builds the shaders (an error is
  // one line naming the shader file and line) and the primitive meshes.
  static Result<std::unique_ptr<Renderer>> create();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws the scene over the whole of `target_framebuffer` (0: the window's or OSMesa's buffer),
  // which is scene.viewport large. Leaves that framebuffer bound and the GL state as Dear ImGui
  // expects it (no depth test, no culling, no stencil).
  void draw(const Scene& scene, unsigned target_framebuffer = 0);

  // MSAA samples in use (0 if the context has no multisampled renderbuffers).
  int samples() const;

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace marionette::render
