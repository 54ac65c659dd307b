// The skin on the GPU (src/render/skin_gpu.cpp, shaders/skin.vert) in an OSMesa context: the
// vertex shader's output, read back by transform feedback, against the CPU reference of eq. 4;
// the renderer's skin path draws without GL errors where the CPU-skinned mesh projects.
#include "skin_gpu.hpp"

#include <gtest/gtest.h>

#include "gl.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/headless/offscreen.hpp"
#include "marionette/motion/clip.hpp"
#include "marionette/motion/skin.hpp"
#include "marionette/render/renderer.hpp"
#include "marionette/session/framing.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

const Viewport kViewport{400, 300};
// float32 on the GPU against double on the CPU: a few ulp of the coordinates, per metre of size
constexpr double kPositionTolerance = 2e-6;  // x characteristic length
constexpr double kNormalTolerance = 2e-5;    // unitless

// One OSMesa context for the whole test binary (one context per process).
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

// A pose away from rest: the model's motion at 1 s, then every joint a little further.
Pose posed(const Model& m) {
  Pose pose(m.skeleton);
  sample_model_motion(m, 1.0, pose.q);
  for (std::size_t k = 0; k < pose.q.size(); ++k) pose.q[k] += 0.15 * std::sin(1.0 + 2.0 * k);
  clamp_to_limits(m.skeleton, pose.q);
  forward_kinematics(m.skeleton, pose);
  return pose;
}

class SkinOnGpu : public ::testing::TestWithParam<const char*> {};

TEST_P(SkinOnGpu, TransformFeedbackMatchesTheCpuReference) {
  offscreen();  // a current context
  const Model m = test::load_bundled(GetParam());
  Result<SkinMesh> skin = make_skin(m.skeleton);
  ASSERT_TRUE(skin.ok()) << skin.error();
  const Pose pose = posed(m);
  std::vector<Rigid> bones;
  skin_bone_transforms(m.skeleton, pose, bones);
  std::vector<Vec3> p, n;
  skin_vertices(*skin, bones, p, &n);

  const int errors_before = render::gl_error_count();
  Result<std::vector<float>> gpu = render::skin_on_gpu(*skin, bones);
  ASSERT_TRUE(gpu.ok()) << gpu.error();
  EXPECT_EQ(render::gl_error_count(), errors_before);
  ASSERT_EQ(gpu->size(), 6 * skin->vertex_count());
  double worst_p = 0.0, worst_n = 0.0, moved = 0.0;
  for (std::size_t v = 0; v < skin->vertex_count(); ++v) {
    const float* g = gpu->data() + 6 * v;
    worst_p = std::max(worst_p, norm(Vec3(g[0], g[1], g[2]) - p[v]));
    worst_n = std::max(worst_n, norm(Vec3(g[3], g[4], g[5]) - n[v]));
    moved = std::max(moved, norm(p[v] - skin->positions[v]));
  }
  const double size = m.skeleton.characteristic_length();
  RecordProperty("max_position_error_m", format_number(worst_p));
  RecordProperty("max_normal_error", format_number(worst_n));
  EXPECT_LE(worst_p, kPositionTolerance * size) << GetParam();
  EXPECT_LE(worst_n, kNormalTolerance) << GetParam();
  EXPECT_GT(moved, 0.05 * size) << "the pose should move the skin";
}

INSTANTIATE_TEST_SUITE_P(Characters, SkinOnGpu, ::testing::Values("hand.model", "humanoid.model"),
                         [](const auto& info) {
                           return std::filesystem::path(info.param).stem().string();
                         });

TEST(SkinRenderer, DrawsTheSkinWhereTheCpuMeshProjects) {
  const Model m = test::load_bundled("hand.model");
  Result<SkinMesh> skin = make_skin(m.skeleton);
  ASSERT_TRUE(skin.ok()) << skin.error();
  const Pose pose = posed(m);
  render::Scene scene;
  scene.skeleton = &m.skeleton;
  scene.pose = &pose;
  scene.viewport = kViewport;
  scene.camera = default_camera(m, kViewport);
  scene.show_joints = false;
  const int errors_before = render::gl_error_count();
  Result<media::Image> rigid = offscreen().render_scene(scene);
  scene.skin = &*skin;
  Result<media::Image> skinned = offscreen().render_scene(scene);
  ASSERT_TRUE(rigid.ok() && skinned.ok());
  EXPECT_EQ(render::gl_error_count(), errors_before);
  // an empty scene: what the background and floor look like
  render::Scene empty = scene;
  empty.skin = nullptr;
  Pose far_pose = pose;
  for (Rigid& w : far_pose.world_from_body) w.translation += Vec3(0, 0, -100);
  empty.pose = &far_pose;
  Result<media::Image> background = offscreen().render_scene(empty);
  ASSERT_TRUE(background.ok());

  // pixels at the projections of vertices facing the eye show the skin, not the background
  std::vector<Rigid> bones;
  skin_bone_transforms(m.skeleton, pose, bones);
  std::vector<Vec3> p, n;
  skin_vertices(*skin, bones, p, &n);
  int covered = 0, checked = 0;
  for (std::size_t v = 0; v < p.size(); v += 97) {
    if (dot(n[v], glm::normalize(scene.camera.eye() - p[v])) < 0.8) continue;
    const Projection proj = world_to_pixel(scene.camera, kViewport, p[v]);
    const int x = static_cast<int>(proj.pixel.x), y = static_cast<int>(proj.pixel.y);
    if (x < 1 || y < 1 || x >= kViewport.width - 1 || y >= kViewport.height - 1) continue;
    int diff = 0;
    for (int c = 0; c < 3; ++c)
      diff = std::max(diff, std::abs(skinned->at(x, y)[c] - background->at(x, y)[c]));
    covered += diff > 24 ? 1 : 0;
    ++checked;
  }
  ASSERT_GT(checked, 20);
  EXPECT_GE(covered, checked * 9 / 10) << covered << " of " << checked;
  // and the skin is not the rigid links
  const media::ImageDiff d = media::compare_images(*rigid, *skinned, 32);
  EXPECT_GT(d.fraction_over, 0.005);
}

}  // namespace
}  // namespace marionette
