// The overlay pass: the markers drawn over the character in its multisampled target (joints,
// pins with their targets and lines, the selected joint's limit arcs, the support polygon, the
// centre of mass), as screen-space quads that shaders/overlay.frag shades as anti-aliased discs,
// rings and lines. Their sizes are in view/markers.hpp, which the mouse's grab zones read too.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "marionette/view/joint_gizmo.hpp"
#include "marionette/view/markers.hpp"
#include "renderer_impl.hpp"

namespace marionette::render {
namespace {

// --- markers, pixels (view/markers.hpp) ---
constexpr float kJointRadius = float(markers::kJointRadius);
constexpr float kJointRing = float(markers::kJointRing);  // ring thickness
constexpr float kJointGrowth = float(markers::kSelectedJointGrowth);
constexpr float kPinPointRadius = float(markers::kPinPointRadius);
constexpr float kTargetRadius = float(markers::kTargetRadius);
constexpr float kTargetRing = float(markers::kTargetRing);
constexpr float kHotGrowth = float(markers::kHotGrowth);  // hovered, dragged or selected pins grow
constexpr float kComRadius = 7.0f;
constexpr float kLineHalfWidth = 0.9f;
constexpr float kArcHalfWidth = 1.4f;    // the selected joint's range
constexpr float kGuideHalfWidth = 0.6f;  // the rest of its circle
constexpr float kOutline = float(markers::kOutline);
constexpr int kCircleSegments = 64;       // per full turn of an arc
constexpr float kAntialiasMargin = 1.5f;  // quads reach this far beyond a shape's edge
constexpr float kMarkerBias = 5.0f;       // markers are depth-tested this much nearer the eye
constexpr float kHiddenAlpha = 0.35f;     // opacity of the parts of markers behind surfaces
// a pin's line is drawn once this many pixels of it show between its two markers
constexpr double kLineMinPixels = 1.0;

const glm::vec4 kJointColor(0.96, 0.96, 0.94, 0.85);
const glm::vec4 kJointAtLimitColor(1.0, 0.42, 0.18, 1.0);  // a joint sitting at a limit
const glm::vec4 kSelectedJointColor(0.35, 0.85, 1.0, 1.0);
const glm::vec4 kArcColors[3] = {{1.0, 0.42, 0.40, 0.95},  // the DOF's arcs: x, y, z or one
                                 {0.55, 0.92, 0.45, 0.95},
                                 {0.45, 0.66, 1.0, 0.95}};
const glm::vec4 kGuideColor(0.95, 0.95, 0.95, 0.35);
const glm::vec4 kNeedleColor(1.0, 1.0, 1.0, 1.0);
const glm::vec4 kSelectedPinColor(0.35, 0.85, 1.0, 1.0);
const glm::vec4 kPinPointColor(0.94, 0.27, 0.22, 1.0);
const glm::vec4 kTargetColor(1.0, 0.83, 0.26, 1.0);
// a held pin (constraints.hpp): blue point, pale blue ring (pulled: red point, yellow ring)
const glm::vec4 kHeldPointColor(0.22, 0.50, 0.96, 1.0);
const glm::vec4 kHeldTargetColor(0.62, 0.84, 1.0, 1.0);
const glm::vec4 kPinLineColor(1.0, 0.90, 0.60, 0.85);
const glm::vec4 kComColor(0.97, 0.97, 0.97, 1.0);
const glm::vec4 kComLineColor(0.97, 0.97, 0.97, 0.45);
const glm::vec4 kSupportColor(0.45, 0.95, 0.55, 0.9);

enum MarkerKind { kDisc = 0, kLine = 1, kComSymbol = 2 };

// Appends the two triangles of a quad around a marker at `pixel`.
void add_marker(std::vector<OverlayVertex>& out, const Vec2& pixel, float depth,
                const glm::vec4& color, float radius, float ring, int kind) {
  const float e = radius + 0.5f * ring + kOutline + kAntialiasMargin;
  const float corners[6][2] = {{-e, -e}, {e, -e}, {e, e}, {-e, -e}, {e, e}, {-e, e}};
  for (const auto& c : corners)
    out.push_back({{static_cast<float>(pixel.x) + c[0], static_cast<float>(pixel.y) + c[1]},
                   {c[0], c[1]},
                   depth,
                   {color.r, color.g, color.b, color.a},
                   {radius, ring, kOutline, static_cast<float>(kind)}});
}

// Appends a line from a to b (pixels), its depth interpolated between da and db.
void add_line(std::vector<OverlayVertex>& out, const Vec2& a, const Vec2& b, float da, float db,
              const glm::vec4& color, float half_width = kLineHalfWidth) {
  const Vec2 d = b - a;
  const double length = glm::length(d);
  if (length < 1e-9) return;
  const Vec2 n = Vec2(-d.y, d.x) / length;
  const float e = half_width + kOutline + kAntialiasMargin;
  const Vec2 p[4] = {a - n * double(e), a + n * double(e), b + n * double(e), b - n * double(e)};
  const float across[4] = {-e, e, e, -e};
  const float depth[4] = {da, da, db, db};
  for (int k : {0, 1, 2, 0, 2, 3})
    out.push_back({{static_cast<float>(p[k].x), static_cast<float>(p[k].y)},
                   {0.0f, across[k]},
                   depth[k],
                   {color.r, color.g, color.b, color.a},
                   {half_width, 0.0f, kOutline, static_cast<float>(kLine)}});
}

// Appends the polyline of an arc from angle a0 to a1 (radians about the mark's axis).
void add_arc(std::vector<OverlayVertex>& out, const JointLimitMark& m, double a0, double a1,
             const OrbitCamera& cam, const Viewport& viewport, const glm::vec4& color,
             float half_width) {
  const int n =
      std::max(2, static_cast<int>(std::ceil(std::abs(a1 - a0) / (2.0 * kPi) * kCircleSegments)));
  Projection prev = world_to_pixel(cam, viewport, m.arc_point(a0));
  for (int i = 1; i <= n; ++i) {
    const Projection next = world_to_pixel(cam, viewport, m.arc_point(a0 + (a1 - a0) * i / n));
    if (prev.in_front && next.in_front)
      add_line(out, prev.pixel, next.pixel, -1.0f, -1.0f, color, half_width);
    prev = next;
  }
}

// The selected joint's limit marks: each rotational DOF's circle (faint), its range (bright),
// the ends of the range and a needle at the current value; a slide's range along its axis.
void add_limit_marks(std::vector<OverlayVertex>& out, const Skeleton& s, const Pose& pose,
                     const OrbitCamera& cam, const Viewport& viewport, int joint) {
  const std::vector<JointLimitMark> marks = joint_limit_marks(s, pose, cam, viewport, joint);
  for (std::size_t i = 0; i < marks.size(); ++i) {
    const JointLimitMark& m = marks[i];
    const glm::vec4& color = kArcColors[marks.size() == 1 ? 1 : i % 3];
    const Projection centre = world_to_pixel(cam, viewport, m.center);
    if (!centre.in_front) continue;
    if (m.rotation) {
      if (m.limited) {
        if (m.upper - m.lower < 2.0 * kPi)
          add_arc(out, m, m.upper, m.lower + 2.0 * kPi, cam, viewport, kGuideColor,
                  kGuideHalfWidth);
        add_arc(out, m, m.lower, m.upper, cam, viewport, color, kArcHalfWidth);
        for (double end : {m.lower, m.upper}) {
          const Projection p = world_to_pixel(cam, viewport, m.arc_point(end));
          if (p.in_front) add_marker(out, p.pixel, -1.0f, color, 2.5f, 0.0f, kDisc);
        }
      } else {
        add_arc(out, m, m.value - kPi, m.value + kPi, cam, viewport, color, kGuideHalfWidth);
      }
      const Projection tip = world_to_pixel(cam, viewport, m.arc_point(m.value));
      if (tip.in_front) {
        add_line(out, centre.pixel, tip.pixel, -1.0f, -1.0f, kNeedleColor, kLineHalfWidth);
        add_marker(out, tip.pixel, -1.0f, kNeedleColor, 3.5f, 0.0f, kDisc);
      }
    } else {
      const Projection a = world_to_pixel(cam, viewport, m.center + m.lower * m.axis);
      const Projection b = world_to_pixel(cam, viewport, m.center + m.upper * m.axis);
      const Projection at = world_to_pixel(cam, viewport, m.center + m.value * m.axis);
      if (a.in_front && b.in_front) {
        add_line(out, a.pixel, b.pixel, -1.0f, -1.0f, color, kArcHalfWidth);
        add_marker(out, a.pixel, -1.0f, color, 2.5f, 0.0f, kDisc);
        add_marker(out, b.pixel, -1.0f, color, 2.5f, 0.0f, kDisc);
      }
      if (at.in_front) add_marker(out, at.pixel, -1.0f, kNeedleColor, 3.5f, 0.0f, kDisc);
    }
  }
}

// Sends a list of marker vertices and draws them with the bound program.
void draw_overlay_list(GLuint vbo, const std::vector<OverlayVertex>& list) {
  if (list.empty()) return;
  GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, vbo));
  GL_CHECK(glBufferData(GL_ARRAY_BUFFER,
                        static_cast<GLsizeiptr>(list.size() * sizeof(OverlayVertex)), list.data(),
                        GL_STREAM_DRAW));
  GL_CHECK(glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(list.size())));
}

}  // namespace

void Renderer::Impl::create_overlay_buffers() {
  GL_CHECK(glGenVertexArrays(1, &overlay_vao));
  GL_CHECK(glGenBuffers(1, &overlay_vbo));
  GL_CHECK(glBindVertexArray(overlay_vao));
  GL_CHECK(glBindBuffer(GL_ARRAY_BUFFER, overlay_vbo));
  const GLsizei stride = sizeof(OverlayVertex);
  const struct {
    GLuint location;
    GLint size;
    std::size_t offset;
  } attributes[] = {{0, 2, offsetof(OverlayVertex, pixel)},
                    {1, 2, offsetof(OverlayVertex, local)},
                    {2, 1, offsetof(OverlayVertex, depth)},
                    {3, 4, offsetof(OverlayVertex, color)},
                    {4, 4, offsetof(OverlayVertex, shape)}};
  for (const auto& a : attributes) {
    GL_CHECK(glEnableVertexAttribArray(a.location));
    GL_CHECK(glVertexAttribPointer(a.location, a.size, GL_FLOAT, GL_FALSE, stride,
                                   reinterpret_cast<const void*>(a.offset)));
  }
}

void Renderer::Impl::build_overlay(const Frame& frame) {
  const Scene& scene = frame.scene;
  tested.clear();
  on_top.clear();
  const OrbitCamera& cam = scene.camera;
  // normalised device depth of a point, moved toward the eye by kMarkerBias pixels
  auto depth_of = [&](const Vec3& p) {
    const Projection proj = world_to_pixel(cam, scene.viewport, p);
    const double bias = kMarkerBias * world_per_pixel(cam, scene.viewport, proj.depth);
    const glm::dvec4 clip = frame.view_projection * glm::dvec4(p - bias * cam.forward(), 1.0);
    return static_cast<float>(std::clamp(clip.z / clip.w, -1.0, 1.0));
  };
  const Skeleton& s = *scene.skeleton;
  const Pose& pose = *scene.pose;
  if (scene.show_joints) {
    // rings: a joint at a limit marked, the selected or hovered one larger
    for (int i = 0; i < s.joint_count(); ++i) {
      if (!has_ring(s, i)) continue;
      const Projection p = world_to_pixel(cam, scene.viewport, pose.world_from_body[i].translation);
      if (!p.in_front) continue;
      const bool selected = i == scene.selected_joint;
      const glm::vec4& color = selected                       ? kSelectedJointColor
                               : joint_at_limit(s, pose.q, i) ? kJointAtLimitColor
                                                              : kJointColor;
      const float grow = selected || i == scene.hot_joint ? kJointGrowth : 0.0f;
      add_marker(on_top, p.pixel, -1.0f, color, kJointRadius + grow, kJointRing, kDisc);
    }
    if (scene.selected_joint >= 0 && scene.selected_joint < s.joint_count())
      add_limit_marks(on_top, s, pose, cam, scene.viewport, scene.selected_joint);
  }
  if (scene.show_pins) {
    for (int i = 0; i < static_cast<int>(scene.pins.size()); ++i) {
      const Pin& pin = scene.pins[i];
      if (pin.link < 0 || pin.link >= s.link_count()) continue;
      const Vec3 reached = point_world(pose, pin.link, pin.p_body);
      const Projection a = world_to_pixel(cam, scene.viewport, reached);
      const Projection b = world_to_pixel(cam, scene.viewport, pin.target);
      if (!a.in_front || !b.in_front) continue;
      const bool selected = i == scene.selected_pin;
      const float grow = i == scene.hot_pin || selected ? kHotGrowth : 0.0f;
      const float da = depth_of(reached), db = depth_of(pin.target);
      // the line runs between the two markers' edges
      const Vec2 along = b.pixel - a.pixel;
      const double length = glm::length(along);
      const double from = kPinPointRadius + grow, to = kTargetRadius + grow;
      if (length > kLineMinPixels + from + to)
        add_line(tested, a.pixel + along * (from / length), b.pixel - along * (to / length), da, db,
                 kPinLineColor);
      add_marker(tested, b.pixel, db,
                 selected ? kSelectedPinColor : (pin.held ? kHeldTargetColor : kTargetColor),
                 kTargetRadius + grow, kTargetRing, kDisc);
      add_marker(tested, a.pixel, da, pin.held ? kHeldPointColor : kPinPointColor,
                 kPinPointRadius + grow, 0.0f, kDisc);
    }
  }
  // the support polygon: its edges and corners on the floor
  for (std::size_t i = 0; i < scene.support.size(); ++i) {
    const Vec3& a = scene.support[i];
    const Vec3& b = scene.support[(i + 1) % scene.support.size()];
    const Projection pa = world_to_pixel(cam, scene.viewport, a);
    const Projection pb = world_to_pixel(cam, scene.viewport, b);
    if (!pa.in_front || !pb.in_front) continue;
    if (scene.support.size() > 1)
      add_line(tested, pa.pixel, pb.pixel, depth_of(a), depth_of(b), kSupportColor);
    add_marker(tested, pa.pixel, depth_of(a), kSupportColor, 2.5f, 0.0f, kDisc);
  }
  if (scene.show_com) {
    const Vec3 com = center_of_mass(s, pose);
    const Vec3 floor_point(com.x, com.y, 0.0);
    const Projection c = world_to_pixel(cam, scene.viewport, com);
    const Projection f = world_to_pixel(cam, scene.viewport, floor_point);
    if (c.in_front && f.in_front) {
      add_line(tested, c.pixel, f.pixel, depth_of(com), depth_of(floor_point), kComLineColor);
      add_marker(tested, f.pixel, depth_of(floor_point), kComColor, 3.0f, 1.5f, kDisc);
    }
    if (c.in_front) add_marker(on_top, c.pixel, -1.0f, kComColor, kComRadius, 0.0f, kComSymbol);
  }
}

void Renderer::Impl::draw_overlay(const Frame& frame) const {
  // markers: the parts behind the character faint, then the visible parts, then those
  // always on top; blending onto transparent black leaves premultiplied colour
  const Program& ov = overlay;
  GL_CHECK(glUseProgram(ov.id()));
  GL_CHECK(glUniform2f(ov.uniform("u_viewport"), float(frame.width), float(frame.height)));
  GL_CHECK(glBindVertexArray(overlay_vao));
  GL_CHECK(glEnable(GL_BLEND));
  GL_CHECK(
      glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA));
  GL_CHECK(glDepthMask(GL_FALSE));
  GL_CHECK(glDepthFunc(GL_GREATER));
  GL_CHECK(glUniform1f(ov.uniform("u_alpha"), kHiddenAlpha));
  draw_overlay_list(overlay_vbo, tested);
  GL_CHECK(glDepthFunc(GL_LEQUAL));
  GL_CHECK(glUniform1f(ov.uniform("u_alpha"), 1.0f));
  draw_overlay_list(overlay_vbo, tested);
  GL_CHECK(glDisable(GL_DEPTH_TEST));
  draw_overlay_list(overlay_vbo, on_top);
  GL_CHECK(glDepthMask(GL_TRUE));
  GL_CHECK(glDepthFunc(GL_LESS));
  GL_CHECK(glDisable(GL_BLEND));
}

}  // namespace marionette::render
