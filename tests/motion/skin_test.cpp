// The skin: its mesh and weights for every bundled character, linear blend skinning (eq. 4) on
// the CPU (picking on the skinned surface: tests/view/skin_picking_test.cpp).
#include "marionette/motion/skin.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include "marionette/motion/clip.hpp"
#include "run_command.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

// Skins are made once per model and process: the hand's and the humanoid's take a moment.
const SkinMesh& skin_of(const std::string& file, const Skeleton& skeleton) {
  static std::map<std::string, std::unique_ptr<SkinMesh>> cache;
  auto& slot = cache[file];
  if (!slot) {
    Result<SkinMesh> made = make_skin(skeleton);
    EXPECT_TRUE(made.ok()) << file << ": " << made.error();
    slot = std::make_unique<SkinMesh>(made.ok() ? std::move(made).value() : SkinMesh{});
  }
  return *slot;
}

const Model& bundled(const std::string& file) {
  static std::map<std::string, std::unique_ptr<Model>> cache;
  auto& slot = cache[file];
  if (!slot) slot = std::make_unique<Model>(test::load_bundled(file));
  return *slot;
}

std::vector<std::string> bundled_files() {
  return test::bundled_list_files();
}

class BundledSkin : public ::testing::TestWithParam<std::string> {};

TEST_P(BundledSkin, WeightsAreAtMostFourNonNegativeAndSumToOne) {
  const Model& model = bundled(GetParam());
  const SkinMesh& skin = skin_of(GetParam(), model.skeleton);
  ASSERT_GT(skin.triangle_count(), 0u);
  ASSERT_EQ(skin.weights.size(), skin.vertex_count());
  ASSERT_EQ(skin.bones.size(), skin.vertex_count());
  ASSERT_EQ(skin.normals.size(), skin.vertex_count());
  ASSERT_EQ(skin.colors.size(), skin.vertex_count());
  static_assert(std::tuple_size_v<std::array<double, kSkinInfluences>> <= 4);
  for (std::size_t v = 0; v < skin.vertex_count(); ++v) {
    double sum = 0.0;
    int used = 0;
    for (int k = 0; k < kSkinInfluences; ++k) {
      const double w = skin.weights[v][k];
      ASSERT_GE(w, 0.0) << "vertex " << v;
      ASSERT_GE(skin.bones[v][k], 0);
      ASSERT_LT(skin.bones[v][k], model.skeleton.link_count());
      used += w > 0.0 ? 1 : 0;
      sum += w;
    }
    ASSERT_GE(used, 1) << "vertex " << v;
    ASSERT_NEAR(sum, 1.0, 1e-12) << "vertex " << v;
    ASSERT_TRUE(is_finite(skin.positions[v]) && is_finite(skin.normals[v]));
    ASSERT_NEAR(norm(skin.normals[v]), 1.0, 1e-9);
    for (int c = 0; c < 3; ++c) ASSERT_TRUE(skin.colors[v][c] >= 0.0 && skin.colors[v][c] <= 1.0);
  }
  for (std::uint32_t i : skin.indices) ASSERT_LT(i, skin.vertex_count());
}

TEST_P(BundledSkin, SkinningAtTheRestPoseGivesTheRestMesh) {
  const Model& model = bundled(GetParam());
  const SkinMesh& skin = skin_of(GetParam(), model.skeleton);
  Pose rest(model.skeleton);
  std::fill(rest.q.begin(), rest.q.end(), 0.0);
  forward_kinematics(model.skeleton, rest);
  std::vector<Rigid> bones;
  skin_bone_transforms(model.skeleton, rest, bones);
  std::vector<Vec3> p, n;
  skin_vertices(skin, bones, p, &n);
  double worst = 0.0, worst_normal = 0.0;
  for (std::size_t v = 0; v < skin.vertex_count(); ++v) {
    worst = std::max(worst, norm(p[v] - skin.positions[v]));
    worst_normal = std::max(worst_normal, norm(n[v] - skin.normals[v]));
  }
  // forward kinematics sums the joint offsets, so T_b is the identity up to rounding
  EXPECT_LE(worst, 1e-14 * model.skeleton.characteristic_length() * 10);
  EXPECT_LE(worst_normal, 1e-14);

  // with exactly identity bones the positions come back bit for bit
  const std::vector<Rigid> identity(bones.size());
  skin_vertices(skin, identity, p, &n);
  for (std::size_t v = 0; v < skin.vertex_count(); ++v) {
    ASSERT_EQ(p[v], skin.positions[v]) << "vertex " << v;
    ASSERT_LT(norm(n[v] - skin.normals[v]), 1e-15) << "vertex " << v;  // rounded normalisation
  }
}

TEST_P(BundledSkin, PosedSkinIsFiniteAndVerticesOnOneBoneMoveRigidly) {
  const Model& model = bundled(GetParam());
  const Skeleton& s = model.skeleton;
  const SkinMesh& skin = skin_of(GetParam(), s);
  Pose pose(s);
  sample_model_motion(model, 1.0, pose.q);
  forward_kinematics(s, pose);
  std::vector<Rigid> bones;
  skin_bone_transforms(s, pose, bones);
  std::vector<Vec3> p, n;
  skin_vertices(skin, bones, p, &n);
  int rigid = 0;
  for (std::size_t v = 0; v < skin.vertex_count(); ++v) {
    ASSERT_TRUE(is_finite(p[v]) && is_finite(n[v])) << "vertex " << v;
    ASSERT_NEAR(norm(n[v]), 1.0, 1e-9);
    if (skin.weights[v][0] == 1.0) {
      const Rigid& t = bones[skin.bones[v][0]];
      ASSERT_LT(norm(p[v] - t.apply(skin.positions[v])), 1e-12);
      ASSERT_LT(norm(n[v] - t.apply_vector(skin.normals[v])), 1e-12);
      ++rigid;
    }
  }
  EXPECT_GT(rigid, 0) << "no vertex is on a single bone";
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = std::filesystem::path(info.param).stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Bundled, BundledSkin, ::testing::ValuesIn(bundled_files()), test_name);

TEST(Skin, BoneTransformsMapRestPointsToTheirPosedPlace) {
  const Model& hand = bundled("hand.model");
  const Skeleton& s = hand.skeleton;
  Pose pose(s);
  sample_model_motion(hand, 0.7, pose.q);
  forward_kinematics(s, pose);
  std::vector<Rigid> bones;
  skin_bone_transforms(s, pose, bones);
  // a body point at rest sits at c_b + p_body; T_b takes it to where the body carries it
  const Vec3 p_body(0.003, -0.002, 0.011);
  for (int b = 0; b < s.link_count(); ++b)
    EXPECT_LT(norm(bones[b].apply(s.center(b) + p_body) - point_world(pose, b, p_body)), 1e-14);
}

TEST(Skin, HandAndHumanoidSkinsAreSplitIntoPiecesAtBranches) {
  const SkinMesh& hand = skin_of("hand.model", bundled("hand.model").skeleton);
  const Skeleton& hs = bundled("hand.model").skeleton;
  // each finger is its own piece, so touching fingers grow no webs
  std::set<int> finger_pieces;
  for (const char* f : {"index_proximal", "middle_proximal", "ring_proximal", "little_proximal"})
    finger_pieces.insert(hand.piece_of_link[hs.find_link(f)]);
  EXPECT_EQ(finger_pieces.size(), 4u);
  EXPECT_EQ(hand.piece_of_link[hs.find_link("index_distal")],
            hand.piece_of_link[hs.find_link("index_proximal")]);
  const Skeleton& us = bundled("humanoid.model").skeleton;
  const SkinMesh& humanoid = skin_of("humanoid.model", us);
  EXPECT_EQ(humanoid.piece_of_link[us.find_link("right_forearm")],
            humanoid.piece_of_link[us.find_link("right_upper_arm")]);
  EXPECT_NE(humanoid.piece_of_link[us.find_link("right_upper_arm")],
            humanoid.piece_of_link[us.find_link("left_upper_arm")]);
}

TEST(Skin, WeightsFollowTheNearestLink) {
  // a vertex in the middle of a phalanx, far from its joints, belongs to that phalanx alone
  const Skeleton& s = bundled("hand.model").skeleton;
  const SkinMesh& skin = skin_of("hand.model", s);
  const int link = s.find_link("middle_proximal");
  const Vec3 mid = 0.5 * (s.center(link) + s.center(s.find_joint("middle_middle")));
  std::size_t nearest = 0;
  for (std::size_t v = 0; v < skin.vertex_count(); ++v)
    if (norm(skin.positions[v] - mid) < norm(skin.positions[nearest] - mid)) nearest = v;
  EXPECT_EQ(skin.bones[nearest][0], link);
  EXPECT_GT(skin.weights[nearest][0], 0.9);
  // and one at the joint between two phalanges is shared between them
  const Vec3 joint = s.center(s.find_joint("middle_middle"));
  std::size_t at_joint = 0;
  for (std::size_t v = 0; v < skin.vertex_count(); ++v)
    if (norm(skin.positions[v] - joint) < norm(skin.positions[at_joint] - joint)) at_joint = v;
  std::set<int> both{skin.bones[at_joint][0], skin.bones[at_joint][1]};
  EXPECT_TRUE(both.count(link) && both.count(s.find_link("middle_middle_phalanx")));
  EXPECT_GT(skin.weights[at_joint][1], 0.2);
}

TEST(Skin, ShapesTooThinForTheGridStayRigid) {
  // the hand's nails and the humanoid's eyes, nose and ears are thinner than 1.5 cells
  const Skeleton& hand = bundled("hand.model").skeleton;
  const SkinMesh& skin = skin_of("hand.model", hand);
  const int distal = hand.find_link("index_distal");
  int nail = -1;
  for (int k = 0; k < static_cast<int>(hand.link(distal).shapes.size()); ++k)
    if (hand.link(distal).shapes[k].type == ShapeType::kEllipsoid) nail = k;
  ASSERT_GE(nail, 0);
  EXPECT_TRUE(is_rigid_shape(skin, distal, nail));
  EXPECT_FALSE(is_rigid_shape(skin, hand.find_link("palm"), 0));
  const Skeleton& humanoid = bundled("humanoid.model").skeleton;
  const SkinMesh& body = skin_of("humanoid.model", humanoid);
  const int head = humanoid.find_link("head");
  int rigid_on_head = 0;
  for (const auto& r : body.rigid_shapes) rigid_on_head += r[0] == head ? 1 : 0;
  EXPECT_GE(rigid_on_head, 4) << "eyes, nose, ears";
  EXPECT_FALSE(is_rigid_shape(body, head, 0)) << "the head itself is skin";
  // a cover stays rigid: the hair (another colour, mostly inside the head)
  const std::vector<Shape>& head_shapes = humanoid.link(head).shapes;
  ASSERT_GE(head_shapes.size(), 2u);
  EXPECT_GT(norm(head_shapes[1].color - head_shapes[0].color), 0.5) << "shape 1 is the hair";
  EXPECT_TRUE(is_rigid_shape(body, head, 1)) << "the hair is a cover";
  // and the fingers' capsules, of nearly the knuckles' colour, stay skin
  const int middle = hand.find_link("index_middle_phalanx");
  for (int k = 0; k < static_cast<int>(hand.link(middle).shapes.size()); ++k) {
    if (hand.link(middle).shapes[k].type == ShapeType::kCapsule) {
      EXPECT_FALSE(is_rigid_shape(skin, middle, k));
    }
  }
}

TEST(Skin, TheCoarseLevelHasTheSameRigidShapesAndFewerTriangles) {
  const Skeleton& hand = bundled("hand.model").skeleton;
  const SkinMesh& skin = skin_of("hand.model", hand);
  ASSERT_NE(skin.coarse, nullptr);
  const SkinMesh& coarse = *skin.coarse;
  EXPECT_EQ(coarse.rigid_shapes, skin.rigid_shapes);
  EXPECT_EQ(coarse.piece_of_link, skin.piece_of_link);
  EXPECT_NEAR(coarse.cell, SkinOptions{}.coarse_factor * skin.cell, 1e-12);
  EXPECT_LT(coarse.triangle_count(), skin.triangle_count() / 4);
  EXPECT_GT(coarse.triangle_count(), 1000u);
  EXPECT_NE(coarse.serial, skin.serial);
  // the same surface: every coarse vertex within a coarse cell of the fine mesh's vertices
  double worst = 0.0;
  for (std::size_t v = 0; v < coarse.vertex_count(); v += 7) {
    double nearest = 1e9;
    for (const Vec3& p : skin.positions) nearest = std::min(nearest, norm(p - coarse.positions[v]));
    worst = std::max(worst, nearest);
  }
  EXPECT_LT(worst, coarse.cell);
  // weights as the fine mesh's: sums of 1
  for (std::size_t v = 0; v < coarse.vertex_count(); ++v) {
    double sum = 0.0;
    for (double w : coarse.weights[v]) sum += w;
    ASSERT_NEAR(sum, 1.0, 1e-9);
  }
}

TEST(Skin, ASkeletonWithoutShapesHasNoSkin) {
  JointDesc root;
  root.name = "root";
  root.type = JointType::kFixed;
  Result<Skeleton> s = Skeleton::create("empty", {root});
  ASSERT_TRUE(s.ok()) << s.error();
  const Result<SkinMesh> skin = make_skin(*s);
  ASSERT_FALSE(skin.ok());
  EXPECT_NE(skin.error().find("no shapes"), std::string::npos) << skin.error();
}

}  // namespace
}  // namespace marionette
