// Picking on the skinned surface: the finger under a ray, rigid nails in front, misses beside.
#include "marionette/view/skin_picking.hpp"

#include <gtest/gtest.h>

#include <map>
#include <memory>

#include "test_models.hpp"

namespace marionette {
namespace {

// The hand and its skin, made once per process (the hand's skin takes a moment).
const Model& hand_model() {
  static const Model hand = test::load_bundled("hand.model");
  return hand;
}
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

TEST(SkinPicking, PickingOnTheSkinReturnsTheFingerUnderTheRay) {
  const Model& hand = hand_model();
  const Skeleton& s = hand.skeleton;
  const SkinMesh& skin = skin_of("hand.model", s);
  Pose pose(s);
  pose.q = test::animated_q(hand, 1.0);
  forward_kinematics(s, pose);
  std::vector<Rigid> bones;
  skin_bone_transforms(s, pose, bones);
  std::vector<Vec3> p, n;
  skin_vertices(skin, bones, p, &n);
  const Viewport viewport{800, 600};
  OrbitCamera camera;
  frame_bounds(camera, viewport, posed_bounds(s, pose));
  // for each finger link: its most-owned vertex facing the camera, picked through its pixel
  int checked = 0;
  for (const char* name :
       {"index_proximal", "index_middle_phalanx", "index_distal", "middle_proximal",
        "middle_middle_phalanx", "ring_proximal", "little_proximal", "thumb_distal"}) {
    const int link = s.find_link(name);
    ASSERT_GE(link, 0) << name;
    std::size_t best = skin.vertex_count();
    for (std::size_t v = 0; v < skin.vertex_count(); ++v) {
      if (skin.bones[v][0] != link || skin.weights[v][0] < 0.9) continue;
      if (dot(n[v], glm::normalize(camera.eye() - p[v])) < 0.5) continue;
      if (best == skin.vertex_count() || skin.weights[v][0] > skin.weights[best][0]) best = v;
    }
    if (best == skin.vertex_count()) continue;  // turned away at this pose
    // aim at the middle of a triangle at that vertex (a ray through a vertex may slip between
    // its triangles)
    Vec3 aim(0.0);
    for (std::size_t t = 0; t < skin.indices.size(); t += 3)
      if (skin.indices[t] == best || skin.indices[t + 1] == best || skin.indices[t + 2] == best) {
        aim = (p[skin.indices[t]] + p[skin.indices[t + 1]] + p[skin.indices[t + 2]]) / 3.0;
        break;
      }
    const Ray ray{camera.eye(), glm::normalize(aim - camera.eye())};
    const PickHit hit = pick_skin(skin, s, p, pose, ray);
    ASSERT_TRUE(hit.hit()) << name;
    // something in front: the skin of another part, or a rigid shape (nail) of another link
    if (hit.shape < 0 && hit.distance < norm(aim - camera.eye()) - 1e-4) continue;
    if (hit.shape >= 0 && hit.link != link) continue;
    EXPECT_EQ(hit.link, link) << name << " picked as " << s.link(hit.link).name;
    EXPECT_LT(norm(point_world(pose, hit.link, hit.p_body) - hit.p_world), 1e-12);
    if (hit.shape >= 0) {
      // a shape drawn rigidly (a nail) in front of the skin
      EXPECT_TRUE(is_rigid_shape(skin, hit.link, hit.shape)) << name;
    } else {
      EXPECT_LT(norm(hit.p_world - aim), 1e-9);
    }
    ++checked;
  }
  EXPECT_GE(checked, 5);
  // and a ray beside the hand misses
  const Ray away{camera.eye(), glm::normalize(camera.right() * 2.0 + camera.forward())};
  EXPECT_FALSE(pick_skin(skin, s, p, pose, away).hit());
}

// The hand's skin at its animation's pose at `time`: the bones, every vertex skinned (the
// reference) and the chunks' boxes.
struct PosedHand {
  const Skeleton& s = hand_model().skeleton;
  const SkinMesh& skin = skin_of("hand.model", s);
  const SkinPickIndex index = make_skin_pick_index(skin);
  Pose pose{s};
  std::vector<Rigid> bones;
  std::vector<Vec3> p;
  std::vector<Aabb> boxes;
  explicit PosedHand(double time) { pose_at(time); }
  void pose_at(double time) {
    pose.q = test::animated_q(hand_model(), time);
    forward_kinematics(s, pose);
    skin_bone_transforms(s, pose, bones);
    skin_vertices(skin, bones, p);
    skin_chunk_bounds(index, bones, boxes);
  }
};

TEST(SkinPicking, ChunkBoxesHoldTheirSkinnedTriangles) {
  const PosedHand h(0.7);
  const SkinMesh& skin = h.skin;
  const std::vector<Vec3>& p = h.p;
  const std::vector<Aabb>& boxes = h.boxes;
  ASSERT_EQ(h.index.rest_bounds.size(),
            (skin.triangle_count() + kSkinPickChunk - 1) / kSkinPickChunk);
  ASSERT_EQ(boxes.size(), h.index.rest_bounds.size());
  double volume = 0.0;
  for (std::size_t t = 0; t < skin.triangle_count(); ++t) {
    const Aabb& box = boxes[t / kSkinPickChunk];
    for (int c = 0; c < 3; ++c) {
      const Vec3& v = p[skin.indices[3 * t + static_cast<std::size_t>(c)]];
      for (int a = 0; a < 3; ++a) {
        ASSERT_GE(v[a], box.lo[a] - 1e-12) << "triangle " << t;
        ASSERT_LE(v[a], box.hi[a] + 1e-12) << "triangle " << t;
      }
    }
  }
  // and they are small: on average under 5% of the posed hand's box
  const Aabb whole = posed_bounds(h.s, h.pose);
  const Vec3 ws = whole.hi - whole.lo;
  for (const Aabb& box : boxes) {
    const Vec3 e = box.hi - box.lo;
    volume += e.x * e.y * e.z;
  }
  EXPECT_LT(volume / static_cast<double>(boxes.size()), 0.05 * ws.x * ws.y * ws.z);
}

TEST(SkinPicking, PickingChunkByChunkGivesTheSameAnswerAsSkinningEveryVertex) {
  PosedHand h(0.7);
  const Skeleton& s = h.s;
  const SkinMesh& skin = h.skin;
  const Pose& pose = h.pose;
  const std::vector<Rigid>& bones = h.bones;
  const std::vector<Vec3>& p = h.p;
  const std::vector<Aabb>& boxes = h.boxes;
  SkinPickVertices vertices;
  vertices.reset(skin.vertex_count());
  OrbitCamera camera;
  frame_bounds(camera, {800, 600}, posed_bounds(s, pose));
  // one ray at the middle of the window (on the palm) skins a small part of the mesh
  const Ray middle = pixel_ray(camera, {800, 600}, {400.5, 300.5});
  ASSERT_EQ(pick_skin(skin, s, bones, boxes, vertices, pose, middle).link,
            pick_skin(skin, s, p, pose, middle).link);
  std::size_t skinned = 0;
  for (std::uint32_t st : vertices.stamp) skinned += st == vertices.generation ? 1 : 0;
  EXPECT_GT(skinned, 0u);
  EXPECT_LT(skinned, skin.vertex_count() / 5) << "vertices skinned for one ray";
  // rays from the camera through a grid over the hand: hits and misses
  int hits = 0;
  for (int y = 0; y < 600; y += 20)
    for (int x = 0; x < 800; x += 20) {
      const Ray ray = pixel_ray(camera, {800, 600}, {x + 0.5, y + 0.5});
      const PickHit all = pick_skin(skin, s, p, pose, ray);
      const PickHit chunked = pick_skin(skin, s, bones, boxes, vertices, pose, ray);
      ASSERT_EQ(all.link, chunked.link) << x << ", " << y;
      if (all.hit()) {
        ++hits;
        EXPECT_EQ(all.distance, chunked.distance);
      }
    }
  EXPECT_GT(hits, 40);
  // a new pose after reset(): the same answer as a fresh skinning there
  h.pose_at(1.9);
  vertices.reset(skin.vertex_count());
  for (int y = 0; y < 600; y += 40)
    for (int x = 0; x < 800; x += 40) {
      const Ray ray = pixel_ray(camera, {800, 600}, {x + 0.5, y + 0.5});
      ASSERT_EQ(pick_skin(skin, s, p, pose, ray).link,
                pick_skin(skin, s, bones, boxes, vertices, pose, ray).link)
          << x << ", " << y;
    }
}

}  // namespace
}  // namespace marionette
