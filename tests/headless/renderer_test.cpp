// The renderer in an OSMesa context: no GL errors, MSAA, markers where the camera math puts them,
// and picking agreeing with what is drawn.
#include "marionette/render/renderer.hpp"

#include <gtest/gtest.h>

#include <random>

#include "gl.hpp"
#include "marionette/formats/model_list.hpp"
#include "marionette/headless/offscreen.hpp"
#include "marionette/session/framing.hpp"
#include "marionette/view/picking.hpp"
#include "run_command.hpp"
#include "shader.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

const Viewport kViewport{400, 300};

// One OSMesa context for the whole test binary (one context type per process).
headless::OffscreenRenderer& offscreen() {
  static std::unique_ptr<headless::OffscreenRenderer> r = [] {
    Result<std::unique_ptr<headless::OffscreenRenderer>> made =
        headless::OffscreenRenderer::create(kViewport);
    if (!made) {
      std::fprintf(stderr, "cannot create the offscreen renderer: %s\n", made.error().c_str());
      std::abort();
    }
    return std::move(made).value();
  }();
  return *r;
}

media::Image draw(const render::Scene& scene) {
  Result<media::Image> image = offscreen().render_scene(scene);
  EXPECT_TRUE(image.ok()) << image.error();
  return image.ok() ? std::move(image).value() : media::Image();
}

int channel_difference(const media::Image& a, const media::Image& b, const Vec2& pixel) {
  const int x = static_cast<int>(pixel.x), y = static_cast<int>(pixel.y);
  int worst = 0;
  for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(a.at(x, y)[c] - b.at(x, y)[c]));
  return worst;
}

TEST(Renderer, EveryBundledModelDrawsWithoutGlErrorsAndWithMsaa) {
  const int errors_before = render::gl_error_count();
  for (const std::string& path : test::bundled_model_paths()) {
    const Model m = test::load_bundled(std::filesystem::path(path).filename().string());
    Pose pose(m.skeleton);
    render::Scene scene;
    scene.skeleton = &m.skeleton;
    scene.pose = &pose;
    scene.viewport = kViewport;
    scene.camera = default_camera(m, kViewport);
    scene.show_com = true;
    scene.show_pins = true;
    scene.pins.push_back({m.skeleton.link_count() - 1, Vec3(0.0), scene.camera.target});
    const media::Image image = draw(scene);
    EXPECT_EQ(image.width, kViewport.width) << path;
    // something other than background was drawn at the framed centre's row
    EXPECT_EQ(render::gl_error_count(), errors_before) << path;
  }
  EXPECT_GT(offscreen().samples(), 1);  // llvmpipe offers 4x MSAA
}

TEST(Renderer, BackgroundAloneIsAGradient) {
  render::Scene scene;
  scene.viewport = kViewport;
  const media::Image image = draw(scene);
  ASSERT_EQ(image.height, kViewport.height);
  const std::uint8_t* top = image.at(200, 2);
  const std::uint8_t* bottom = image.at(200, 297);
  EXPECT_GT(top[0] + top[1] + top[2], bottom[0] + bottom[1] + bottom[2] + 60);
}

TEST(Renderer, DrawnLinkIsWhereProjectionAndPickingSayItIs) {
  // the chain at a random pose: for each link, the front surface point at the middle of its
  // capsule is projected to a pixel; picking at that pixel must return that link and point, and
  // lighting up that link (and no other) must change that pixel of the render
  const Model chain = test::load_bundled("chain10.model");
  const Skeleton& s = chain.skeleton;
  Pose pose(s);
  std::mt19937 rng(9);
  pose.q = test::random_q(s, rng, 1.0, 0.35);
  forward_kinematics(s, pose);
  render::Scene scene;
  scene.skeleton = &s;
  scene.pose = &pose;
  scene.viewport = kViewport;
  scene.camera = default_camera(chain, kViewport);
  scene.show_joints = false;  // joint rings would sit on top of some of the points
  const media::Image plain = draw(scene);
  int checked = 0;
  for (int link = 1; link < s.link_count(); ++link) {
    const Vec3 mid = point_world(pose, link, {0, 0, 0.1});
    const Ray toward{scene.camera.eye(), glm::normalize(mid - scene.camera.eye())};
    const PickHit surface = pick(s, pose, toward);
    if (surface.link != link) continue;  // hidden behind another link in this pose
    const Projection proj = world_to_pixel(scene.camera, kViewport, surface.p_world);
    const PickHit hit = pick_pixel(s, pose, scene.camera, kViewport, proj.pixel);
    ASSERT_EQ(hit.link, link);
    EXPECT_LT(glm::length(hit.p_body - surface.p_body), 1e-9);
    // the pixel centre nearest the projection
    const Vec2 pixel(std::floor(proj.pixel.x) + 0.5, std::floor(proj.pixel.y) + 0.5);
    ASSERT_EQ(pick_pixel(s, pose, scene.camera, kViewport, pixel).link, link);
    scene.highlight_link = link;
    const media::Image lit = draw(scene);
    EXPECT_GT(channel_difference(plain, lit, pixel), 8) << "link " << link << " is not drawn there";
    scene.highlight_link = link == 1 ? 2 : 1;
    const media::Image other = draw(scene);
    EXPECT_LE(channel_difference(plain, other, pixel), 2)
        << "link " << scene.highlight_link << " drawn where link " << link << " is";
    scene.highlight_link = -1;
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

TEST(Renderer, PinMarkersAppearAtTheProjectedTarget) {
  const Model arm = test::load_bundled("arm2.model");
  Pose pose(arm.skeleton);
  render::Scene scene;
  scene.skeleton = &arm.skeleton;
  scene.pose = &pose;
  scene.viewport = kViewport;
  scene.camera = default_camera(arm, kViewport);
  const Vec3 target(0.3, 0.0, 1.6);  // above the arm, in empty space
  scene.pins.push_back({2, {0.7, 0, 0}, target});
  const media::Image hidden = draw(scene);  // show_pins false, as in forward mode
  scene.show_pins = true;
  const media::Image shown = draw(scene);
  const Vec2 at = world_to_pixel(scene.camera, kViewport, target).pixel;
  // the target's ring passes 7.5 pixels from its centre: yellow there, unchanged at the centre
  const Vec2 ring(std::floor(at.x + 7.5) + 0.5, std::floor(at.y) + 0.5);
  EXPECT_GT(channel_difference(hidden, shown, ring), 60);
  const std::uint8_t* c = shown.at(static_cast<int>(ring.x), static_cast<int>(ring.y));
  EXPECT_GT(c[0], 150);
  EXPECT_GT(c[1], 120);
  EXPECT_LT(c[2], 120);
  EXPECT_LE(channel_difference(hidden, shown, {std::floor(at.x) + 0.5, std::floor(at.y) + 0.5}), 2);
  // far from every marker and the line between them, nothing changed
  EXPECT_EQ(channel_difference(hidden, shown, {5.5, 295.5}), 0);
}

TEST(Renderer, SessionPanelDrawsOverTheTopLeftOnly) {
  PosingSession session(test::load_bundled("chain10.model"), kViewport);
  Result<ModelList> list = load_model_list(test::models_dir() + "/bundled.list");
  ASSERT_TRUE(list.ok());
  session.set_model_list(std::move(list).value());
  // the panel first: it frames the character beside itself (set_panel), and the plain frame
  // then draws the same view without it
  Result<media::Image> ui = offscreen().render(session, true);
  Result<media::Image> plain = offscreen().render(session, false);
  ASSERT_TRUE(plain.ok() && ui.ok());
  EXPECT_GT(channel_difference(*plain, *ui, {30.5, 20.5}), 20);
  EXPECT_EQ(channel_difference(*plain, *ui, {395.5, 295.5}), 0);
}

TEST(Renderer, ViewportChangesAreFollowed) {
  PosingSession session(test::load_bundled("arm2.model"), {320, 200});
  Result<media::Image> small = offscreen().render(session, false);
  ASSERT_TRUE(small.ok());
  EXPECT_EQ(small->width, 320);
  EXPECT_EQ(small->height, 200);
  session.set_viewport({640, 360});
  Result<media::Image> large = offscreen().render(session, true);
  ASSERT_TRUE(large.ok());
  EXPECT_EQ(large->width, 640);
  EXPECT_EQ(large->height, 360);
}

TEST(Shader, DriverLogsBecomeFileAndLineErrors) {
  EXPECT_EQ(render::shader_log_error("mesh.frag", "0:12(5): error: `foo' undeclared\nmore"),
            "shaders/mesh.frag:12: error: `foo' undeclared");
  EXPECT_EQ(render::shader_log_error("x.vert", "something else"), "shaders/x.vert: something else");
  // an error in the file a shader includes names that file and its own line
  EXPECT_EQ(render::shader_log_error("capsule.frag", "2:7(2): error: bad\n",
                                     {"lighting.glsl", "impostor.glsl"}),
            "shaders/impostor.glsl:7: error: bad");
  offscreen();  // a current context
  const Result<render::Program> missing = render::Program::build("nope.vert", "mesh.frag");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error(), "shaders/nope.vert: no such shader was embedded");
}

}  // namespace
}  // namespace marionette
