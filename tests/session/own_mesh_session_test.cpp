// A character with a mesh of its own (Model::mesh: a URDF's mesh visuals, an imported skinned
// character) in the posing session: shown by default, picked on the mesh, posed by IK through
// presses on it, keyed and undone, exported as drawn; the state JSON's pins in URDF link frames.
// No GL.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "environment_skip.hpp"
#include "json.hpp"
#include "marionette/formats/json_writer.hpp"
#include "marionette/formats/link_frames.hpp"
#include "marionette/formats/model_file.hpp"
#include "marionette/session/posing_session.hpp"
#include "marionette/view/skin_picking.hpp"
#include "run_command.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

const Viewport kViewport{800, 600};

// A pixel where the mesh of `link` faces the camera and is what picking finds there, or (-1, -1).
Vec2 mesh_pixel_of(const PosingSession& session, int link) {
  const SkinMesh& mesh = *session.skin();
  std::vector<Rigid> bones;
  std::vector<Vec3> p, n;
  skin_bone_transforms(session.skeleton(), session.pose(), bones);
  skin_vertices(mesh, bones, p, &n);
  const OrbitCamera& camera = session.camera();
  for (std::size_t v = 0; v < mesh.vertex_count(); v += 7) {
    if (mesh.bones[v][0] != link || mesh.weights[v][0] < 0.9) continue;
    if (dot(n[v], glm::normalize(camera.eye() - p[v])) < 0.5) continue;
    const Vec2 at = glm::round(world_to_pixel(camera, kViewport, p[v]).pixel);
    if (pick_skin(mesh, session.skeleton(), p, session.pose(), pixel_ray(camera, kViewport, at))
            .link == link)
      return at;
  }
  return Vec2(-1.0);
}

Model load(const std::string& path) {
  Result<Model> m = load_model(path);
  if (!m) ADD_FAILURE() << m.error();
  return std::move(m).value();
}

// Presses on the mesh of `link`, drags down by 60 px over a few frames: a new pin is on that link
// (beside the feet a standing character has planted), the pose moves, the pinned point follows its
// target.
void press_and_drag(PosingSession& session, int link) {
  const Vec2 press = mesh_pixel_of(session, link);
  ASSERT_GE(press.x, 0.0) << "no pixel shows link " << session.skeleton().link(link).name;
  const std::vector<double> before = session.pose().q;
  session.mouse_move(press);
  EXPECT_EQ(session.hovered_link(), link);
  const std::size_t planted = session.pins().size();
  session.mouse_down(MouseButton::kLeft, press, false);
  ASSERT_EQ(session.pins().size(), planted + 1);
  const int pin = static_cast<int>(planted);
  EXPECT_EQ(session.pins()[planted].link, link);
  for (int i = 1; i <= 6; ++i) session.mouse_move(press + Vec2(0, 10.0 * i));
  session.mouse_up(MouseButton::kLeft, press + Vec2(0, 60));
  for (int frame = 0; frame < 120; ++frame) session.update(1.0 / 60.0);
  EXPECT_NE(session.pose().q, before);
  EXPECT_LT(glm::length(session.reached(pin) - session.pins()[planted].target),
            0.02 * session.skeleton().characteristic_length());
}

TEST(OwnMeshSession, TheMeshedArmShowsItsMeshesAndIsPosedThroughThem) {
  PosingSession session(test::load_bundled("meshed_arm.urdf"), kViewport);
  ASSERT_TRUE(session.skin_visible());
  EXPECT_EQ(session.skin(), session.model().mesh.get());
  session.set_mode(PoseMode::kInverse);
  press_and_drag(session, session.skeleton().find_link("panda_link5"));
  // S: the rigid links (the boxes around the meshes), and back
  session.toggle_skin();
  EXPECT_FALSE(session.skin_visible());
  session.toggle_skin();
  EXPECT_EQ(session.skin(), session.model().mesh.get());
}

TEST(OwnMeshSession, AnImportedCharacterIsPosedKeyedAndUndone) {
  const std::string file = "/usr/share/assimp/models/X/Testwuson.X";
  if (!std::filesystem::exists(file)) MARIONETTE_SKIP() << "no assimp-testmodels";
  PosingSession session(load(file), kViewport);
  ASSERT_TRUE(session.skin_visible());
  session.set_mode(PoseMode::kInverse);
  // the link whose mesh shows on most sampled pixels: a body part, not a toe
  int link = -1;
  std::size_t most = 0;
  for (int l = 1; l < session.skeleton().link_count(); ++l) {
    std::size_t owned = 0;
    for (const auto& b : session.skin()->bones) owned += b[0] == l;
    if (owned > most && mesh_pixel_of(session, l).x >= 0.0) most = owned, link = l;
  }
  ASSERT_GE(link, 0);
  press_and_drag(session, link);
  session.store_key();
  ASSERT_EQ(session.clip().keys.size(), 1u);
  EXPECT_EQ(session.clip().keys[0].q, session.pose().q);
  EXPECT_TRUE(session.undo());
  EXPECT_TRUE(session.clip().keys.empty());
}

TEST(OwnMeshSession, TheSkinChoiceOutlivesACharacterWithItsOwnMesh) {
  PosingSession session(test::load_bundled("arm2.model"), kViewport);
  EXPECT_FALSE(session.skin_visible());
  session.set_model(test::load_bundled("meshed_arm.urdf"));
  EXPECT_TRUE(session.skin_visible());  // its meshes, by default
  session.set_model(test::load_bundled("arm2.model"));
  EXPECT_FALSE(session.skin_visible()) << "the meshes' default is not a choice for the next one";
  session.toggle_skin();  // chosen
  session.set_model(test::load_bundled("meshed_arm.urdf"));
  session.set_model(test::load_bundled("chain10.model"));
  EXPECT_TRUE(session.skin_visible());
  ASSERT_NE(session.skin(), nullptr);
  EXPECT_EQ(session.skin()->link_count, session.skeleton().link_count());
}

TEST(OwnMeshSession, StateJsonPinsAreInTheUrdfLinkFrame) {
  PosingSession session(test::load_bundled("panda_like.urdf"), kViewport);
  const int flange = session.skeleton().find_link("panda_link8");
  const Vec3 tool(0.0, 0.0, 0.1);  // 0.1 m along the flange's z, as a ROS user gives it
  const Vec3 p_body = body_point_from_frame(session.model(), flange, tool);
  EXPECT_GT(norm(p_body - tool), 0.05) << "the flange frame is turned from the body frame";
  session.add_pin({flange, p_body, point_world(session.pose(), flange, p_body)});
  JsonWriter json;
  json.begin_object();
  write_session_state(json, session);
  json.end_object();
  const auto doc = test::parse_json(json.str());
  ASSERT_TRUE(doc.has_value());
  const std::vector<double> written =
      (*doc).at("pins")[0].at("body_point").get<std::vector<double>>();
  EXPECT_LT(norm(Vec3(written[0], written[1], written[2]) - tool), 1e-12);
}

TEST(OwnMeshSession, CtrlEExportsWhatIsDrawnBesideTheClipFile) {
  const std::string dir = test::make_temp_dir("session_gltf");
  PosingSession session(test::load_bundled("meshed_arm.urdf"), kViewport);
  session.set_clip_path(dir + "/arm.clip");
  EXPECT_EQ(session.gltf_path(), std::filesystem::path(dir + "/arm.glb"));
  ASSERT_TRUE(session.export_gltf().ok()) << session.status();
  EXPECT_NE(session.info().find("exported " + dir + "/arm.glb: 10 joints, 15872 triangles"),
            std::string::npos)
      << session.info();
  session.toggle_skin();  // the boxes instead of the meshes
  ASSERT_TRUE(session.export_gltf().ok());
  EXPECT_EQ(session.info().find("15872 triangles"), std::string::npos) << session.info();
  // a failed export says why and leaves the old file
  const auto size = std::filesystem::file_size(dir + "/arm.glb");
  session.set_clip_path("/nonexistent/dir/arm.clip");
  EXPECT_FALSE(session.export_gltf().ok());
  EXPECT_NE(session.status().find("cannot export glTF"), std::string::npos);
  EXPECT_EQ(std::filesystem::file_size(dir + "/arm.glb"), size);
}

}  // namespace
}  // namespace marionette
