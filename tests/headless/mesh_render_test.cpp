// A character's own mesh drawn by `marionette render` (the skin pass): a URDF's meshes in their
// colours where the camera math puts them, not the rigid links; an imported character moving with
// its animation.
#include <gtest/gtest.h>

#include "environment_skip.hpp"
#include "marionette/formats/model_file.hpp"
#include "marionette/media/image.hpp"
#include "marionette/view/skin_picking.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

using test::marionette_exe;
using test::run_command;

const Viewport kSize{400, 300};

media::Image render(const std::string& args, const std::string& png) {
  const auto r = run_command(marionette_exe() + " render --size 400x300 " + args + " --out " + png);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  Result<media::Image> image = media::read_png(png);
  EXPECT_TRUE(image.ok()) << image.error();
  return image.ok() ? std::move(image).value() : media::Image();
}

double luminance(const media::Image& image, const Vec2& pixel) {
  const std::uint8_t* c = image.at(static_cast<int>(pixel.x), static_cast<int>(pixel.y));
  return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
}

TEST(MeshRender, TheMeshedArmsMeshesAreDrawnInTheirColours) {
  const std::string dir = test::make_temp_dir("mesh_render");
  const std::string model = test::models_dir() + "/meshed_arm.urdf";
  const std::string camera = " --camera 30deg,10deg,1.8,0.1,0,0.5";
  const media::Image meshes = render("--model " + model + camera, dir + "/meshes.png");
  const media::Image links = render("--model " + model + camera + " --links", dir + "/links.png");
  ASSERT_EQ(meshes.width, kSize.width);
  EXPECT_GT(media::compare_images(meshes, links, 24).fraction_over, 0.01)
      << "the boxes, not meshes";

  // where the mesh's white and dark vertices show (picking on the CPU agrees), the pixels are
  // light and dark
  const Result<Model> m = load_model(model);
  ASSERT_TRUE(m.ok()) << m.error();
  const SkinMesh& mesh = *m->mesh;
  OrbitCamera cam;
  cam.yaw = 30 * kPi / 180;
  cam.pitch = 10 * kPi / 180;
  cam.distance = 1.8;
  cam.target = {0.1, 0, 0.5};
  // the pose render draws: the model's animation at time 0
  Pose pose(m->skeleton);
  sample_model_motion(*m, 0.0, pose.q);
  forward_kinematics(m->skeleton, pose);
  std::vector<Rigid> bones;
  std::vector<Vec3> p, n;
  skin_bone_transforms(m->skeleton, pose, bones);
  skin_vertices(mesh, bones, p, &n);
  double white = 0, dark = 0;
  int n_white = 0, n_dark = 0;
  for (std::size_t v = 0; v < mesh.vertex_count(); v += 5) {
    if (dot(n[v], glm::normalize(cam.eye() - p[v])) < 0.6) continue;
    const Vec2 at = glm::floor(world_to_pixel(cam, kSize, p[v]).pixel) + Vec2(0.5);
    if (at.x < 0 || at.y < 0 || at.x >= kSize.width || at.y >= kSize.height) continue;
    const PickHit hit = pick_skin(mesh, m->skeleton, p, pose, pixel_ray(cam, kSize, at));
    if (!hit.hit() || norm(hit.p_world - p[v]) > 0.01) continue;  // hidden
    if (mesh.colors[v].x > 0.9) white += luminance(meshes, at), ++n_white;
    if (mesh.colors[v].x < 0.25) dark += luminance(meshes, at), ++n_dark;
  }
  ASSERT_GT(n_white, 20);
  ASSERT_GT(n_dark, 5);
  EXPECT_GT(white / n_white, dark / n_dark + 80) << white / n_white << " vs " << dark / n_dark;
}

TEST(MeshRender, AnImportedCharacterMovesWithItsAnimation) {
  const std::string file = "/usr/share/assimp/models/X/Testwuson.X";
  if (!std::filesystem::exists(file)) MARIONETTE_SKIP() << "no assimp-testmodels";
  const std::string dir = test::make_temp_dir("import_render");
  const std::string camera = " --camera 60deg,15deg,3,0,0,0.4";
  const media::Image a = render("--model " + file + camera + " --time 0", dir + "/a.png");
  const media::Image b = render("--model " + file + camera + " --time 0.4", dir + "/b.png");
  const media::Image walk =
      render("--model " + file + camera + " --time 0.4 --animation Wuson_Walk", dir + "/w.png");
  EXPECT_GT(media::compare_images(a, b, 24).fraction_over, 0.005);
  EXPECT_GT(media::compare_images(b, walk, 24).fraction_over, 0.005);
}

}  // namespace
}  // namespace marionette
