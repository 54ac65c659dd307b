#include "marionette/view/picking.hpp"

#include <gtest/gtest.h>

#include <random>

#include "test_models.hpp"

namespace marionette {
namespace {

constexpr double kTolerance = 1e-9;

void expect_vec_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

Ray ray(const Vec3& origin, const Vec3& direction) {
  return {origin, direction / norm(direction)};
}

// --- single primitives in their own frame ---

TEST(IntersectShape, BoxFacesAndMisses) {
  const Vec3 h(1.0, 0.5, 0.25);
  EXPECT_NEAR(*intersect_shape(ray({-5, 0, 0}, {1, 0, 0}), ShapeType::kBox, h), 4.0, kTolerance);
  EXPECT_NEAR(*intersect_shape(ray({0.3, 3, 0.1}, {0, -1, 0}), ShapeType::kBox, h), 2.5,
              kTolerance);
  EXPECT_NEAR(*intersect_shape(ray({0, 0, -1}, {0, 0, 1}), ShapeType::kBox, h), 0.75, kTolerance);
  EXPECT_FALSE(intersect_shape(ray({-5, 0.6, 0}, {1, 0, 0}), ShapeType::kBox, h));  // passes by
  EXPECT_FALSE(intersect_shape(ray({-5, 0, 0}, {-1, 0, 0}), ShapeType::kBox, h));   // away
  EXPECT_FALSE(intersect_shape(ray({-5, 0, 0}, {1, 1, 0}), ShapeType::kBox, h));    // above it
  // from inside: where it leaves
  EXPECT_NEAR(*intersect_shape(ray({0, 0, 0}, {1, 0, 0}), ShapeType::kBox, h), 1.0, kTolerance);
  // diagonal onto an edge region
  const auto t = intersect_shape(ray({-2, -2, 0}, {1, 1, 0}), ShapeType::kBox, h);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, std::sqrt(2.0) * 1.5, kTolerance);  // enters the y slab last, at y = -0.5
}

TEST(IntersectShape, Sphere) {
  const Vec3 h(0.5);
  EXPECT_NEAR(*intersect_shape(ray({0, -3, 0}, {0, 1, 0}), ShapeType::kSphere, h), 2.5, kTolerance);
  // off-centre by 0.3: enters at sqrt(0.25 - 0.09) = 0.4 before the centre plane
  EXPECT_NEAR(*intersect_shape(ray({0.3, -3, 0}, {0, 1, 0}), ShapeType::kSphere, h), 2.6,
              kTolerance);
  EXPECT_FALSE(intersect_shape(ray({0.51, -3, 0}, {0, 1, 0}), ShapeType::kSphere, h));
  EXPECT_FALSE(intersect_shape(ray({0, -3, 0}, {0, -1, 0}), ShapeType::kSphere, h));
  EXPECT_NEAR(*intersect_shape(ray({0, 0, 0}, {0, 0, 1}), ShapeType::kSphere, h), 0.5, kTolerance);
}

TEST(IntersectShape, Ellipsoid) {
  const Vec3 h(2.0, 1.0, 0.5);
  EXPECT_NEAR(*intersect_shape(ray({-5, 0, 0}, {1, 0, 0}), ShapeType::kEllipsoid, h), 3.0,
              kTolerance);
  EXPECT_NEAR(*intersect_shape(ray({0, -5, 0}, {0, 1, 0}), ShapeType::kEllipsoid, h), 4.0,
              kTolerance);
  EXPECT_NEAR(*intersect_shape(ray({0, 0, 5}, {0, 0, -1}), ShapeType::kEllipsoid, h), 4.5,
              kTolerance);
  // x = 1.6: y^2 = 1 - 0.64 -> the surface is at y = -0.6
  EXPECT_NEAR(*intersect_shape(ray({1.6, -5, 0}, {0, 1, 0}), ShapeType::kEllipsoid, h), 4.4,
              kTolerance);
  EXPECT_FALSE(intersect_shape(ray({0, -5, 0.6}, {0, 1, 0}), ShapeType::kEllipsoid, h));
  EXPECT_FALSE(intersect_shape(ray({2.1, -5, 0}, {0, 1, 0}), ShapeType::kEllipsoid, h));
}

TEST(IntersectShape, CylinderSideAndFlatCaps) {
  const Vec3 h(0.5, 0.5, 1.0);  // radius 0.5, z in [-1, 1]
  EXPECT_NEAR(*intersect_shape(ray({-3, 0, 0.9}, {1, 0, 0}), ShapeType::kCylinder, h), 2.5,
              kTolerance);
  EXPECT_NEAR(*intersect_shape(ray({0.2, 0, 4}, {0, 0, -1}), ShapeType::kCylinder, h), 3.0,
              kTolerance);  // onto the flat top
  EXPECT_FALSE(intersect_shape(ray({-3, 0, 1.1}, {1, 0, 0}), ShapeType::kCylinder, h));
  EXPECT_FALSE(intersect_shape(ray({0.6, 0, 4}, {0, 0, -1}), ShapeType::kCylinder, h));
  // slanted through the top rim: enters through the cap at z = 1
  const auto t = intersect_shape(ray({0, 0, 3}, {0.2, 0, -1}), ShapeType::kCylinder, h);
  ASSERT_TRUE(t);
  EXPECT_NEAR(*t, 2.0 * std::sqrt(1.04), kTolerance);
  // from inside along the axis: the cap it leaves through
  EXPECT_NEAR(*intersect_shape(ray({0, 0, 0.25}, {0, 0, 1}), ShapeType::kCylinder, h), 0.75,
              kTolerance);
}

TEST(IntersectShape, CapsuleRoundEnds) {
  const Vec3 h(0.5, 0.5, 1.0);  // radius 0.5, segment z in [-1, 1]
  EXPECT_NEAR(*intersect_shape(ray({0, 0, 4}, {0, 0, -1}), ShapeType::kCapsule, h), 2.5,
              kTolerance);  // the top of the end sphere, 0.5 above the segment's end
  EXPECT_NEAR(*intersect_shape(ray({-3, 0, 0}, {1, 0, 0}), ShapeType::kCapsule, h), 2.5,
              kTolerance);
  // beside the cylinder's flat cap but inside the capsule's round end
  EXPECT_NEAR(*intersect_shape(ray({-3, 0, 1.3}, {1, 0, 0}), ShapeType::kCapsule, h), 2.6,
              kTolerance);
  EXPECT_FALSE(intersect_shape(ray({-3, 0, 1.3}, {1, 0, 0}), ShapeType::kCylinder, h));
  EXPECT_FALSE(intersect_shape(ray({-3, 0, 1.51}, {1, 0, 0}), ShapeType::kCapsule, h));
  // near the rim of the round end, outside it: (0.45, 1.3) is 0.54 from the end sphere's centre
  EXPECT_FALSE(intersect_shape(ray({0.45, -3, 1.3}, {0, 1, 0}), ShapeType::kCapsule, h));
  EXPECT_TRUE(intersect_shape(ray({0.45, -3, 0.95}, {0, 1, 0}), ShapeType::kCapsule, h));
  // from inside: out through the round end
  EXPECT_NEAR(*intersect_shape(ray({0, 0, 0}, {0, 0, -1}), ShapeType::kCapsule, h), 1.5,
              kTolerance);
  // a zero-length capsule is a sphere
  EXPECT_NEAR(*intersect_shape(ray({0, -2, 0}, {0, 1, 0}), ShapeType::kCapsule, {0.5, 0.5, 0.0}),
              1.5, kTolerance);
}

TEST(IntersectShape, RandomRaysAgreeWithPointTests) {
  // every hit point lies on the surface: the point is inside for t a little larger (entry) or
  // outside for t a little larger (exit), and misses pass outside for a sampled set of t
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3 h(0.4, 0.3, 0.6);
  auto inside = [&](ShapeType type, const Vec3& p) {
    switch (type) {
      case ShapeType::kBox:
        return std::abs(p.x) <= h.x && std::abs(p.y) <= h.y && std::abs(p.z) <= h.z;
      case ShapeType::kSphere:
        return norm(p) <= h.x;
      case ShapeType::kEllipsoid:
        return norm(p / h) <= 1.0;
      case ShapeType::kCylinder:
        return std::hypot(p.x, p.y) <= h.x && std::abs(p.z) <= h.z;
      case ShapeType::kCapsule: {
        const double z = std::clamp(p.z, -h.z, h.z);
        return norm(p - Vec3(0, 0, z)) <= h.x;
      }
    }
    return false;
  };
  for (ShapeType type : {ShapeType::kBox, ShapeType::kSphere, ShapeType::kEllipsoid,
                         ShapeType::kCylinder, ShapeType::kCapsule}) {
    const Vec3 half = type == ShapeType::kSphere ? Vec3(h.x)
                      : (type == ShapeType::kCylinder || type == ShapeType::kCapsule)
                          ? Vec3(h.x, h.x, h.z)
                          : h;
    int hits = 0, misses = 0;
    for (int i = 0; i < 400; ++i) {
      const Vec3 origin = 3.0 * Vec3(u(rng), u(rng), u(rng));
      const Ray r = ray(origin, 0.7 * Vec3(u(rng), u(rng), u(rng)) - origin);  // near the shape
      if (inside(type, r.origin)) continue;
      const auto t = intersect_shape(r, type, half);
      if (t) {
        ++hits;
        EXPECT_FALSE(inside(type, r.at(*t - 1e-6))) << shape_type_name(type);
        EXPECT_TRUE(inside(type, r.at(*t + 1e-6))) << shape_type_name(type);
      } else {
        ++misses;
        for (double s = 0.0; s < 8.0; s += 0.01)
          ASSERT_FALSE(inside(type, r.at(s))) << shape_type_name(type) << " missed at t = " << s;
      }
    }
    EXPECT_GT(hits, 100) << shape_type_name(type);  // the sample exercised both branches
    EXPECT_GT(misses, 20) << shape_type_name(type);
  }
}

// --- links in the world ---

// A revolute chain along x: link i at x = i, each a box, sphere, ellipsoid, cylinder or capsule.
Skeleton primitive_row() {
  std::vector<JointDesc> joints;
  const ShapeType types[] = {ShapeType::kBox, ShapeType::kSphere, ShapeType::kEllipsoid,
                             ShapeType::kCylinder, ShapeType::kCapsule};
  for (int i = 0; i < 5; ++i) {
    JointDesc d;
    d.name = std::string(shape_type_name(types[i]));
    d.type = JointType::kRevolute;
    d.parent = i - 1;
    d.center = {static_cast<double>(i), 0, 0};
    d.axis = {0, 0, 1};
    Shape s;
    s.type = types[i];
    s.size = types[i] == ShapeType::kBox ? Vec3(0.4) : Vec3(0.2, 0.15, 0.1);
    if (types[i] == ShapeType::kCylinder || types[i] == ShapeType::kCapsule) {
      s.from = {0, 0, -0.2};
      s.to = {0, 0, 0.2};
      s.size = Vec3(0.2);
    }
    d.link.shapes.push_back(s);
    joints.push_back(d);
  }
  return std::move(Skeleton::create("row", joints)).value();
}

TEST(Pick, EveryPrimitiveTypeFromTheFront) {
  const Skeleton s = primitive_row();
  const Pose pose(s);
  for (int i = 0; i < 5; ++i) {
    const PickHit hit = pick(s, pose, ray({static_cast<double>(i), -5, 0.01}, {0, 1, 0}));
    ASSERT_TRUE(hit.hit()) << i;
    EXPECT_EQ(hit.link, i);
    EXPECT_EQ(hit.shape, 0);
    // box half 0.2, sphere 0.2, ellipsoid y semi-axis 0.15, cylinder and capsule radius 0.2
    double front = 0.2;
    if (i == 1) front = std::sqrt(0.2 * 0.2 - 0.01 * 0.01);
    if (i == 2) front = 0.15 * std::sqrt(1.0 - 0.01 * 0.01 / (0.1 * 0.1));
    EXPECT_NEAR(hit.p_world.y, -front, 1e-9) << shape_type_name(s.link(i).shapes[0].type);
    EXPECT_NEAR(hit.distance, 5.0 - front, 1e-9);
    expect_vec_near(hit.p_body, hit.p_world - Vec3(i, 0, 0), 1e-12);
  }
}

TEST(Pick, MissesReturnMinusOne) {
  const Skeleton s = primitive_row();
  const Pose pose(s);
  EXPECT_EQ(pick(s, pose, ray({0.5, -5, 0}, {0, 1, 0})).link, -1);  // between box and sphere
  EXPECT_EQ(pick(s, pose, ray({0, -5, 1}, {0, 1, 0})).link, -1);    // above the row
  EXPECT_EQ(pick(s, pose, ray({0, -5, 0}, {0, -1, 0})).link, -1);   // facing away
  const PickHit none = pick(s, pose, ray({-3, 3, 3}, {0, 0, 1}));
  EXPECT_FALSE(none.hit());
  EXPECT_EQ(none.shape, -1);
}

TEST(Pick, TwoLinksAlongTheRayReturnTheNearer) {
  const Skeleton s = primitive_row();
  const Pose pose(s);
  // along the row from the right: the capsule (link 4) is hit first, then the cylinder, ...
  const PickHit from_right = pick(s, pose, ray({10, 0, 0}, {-1, 0, 0}));
  EXPECT_EQ(from_right.link, 4);
  EXPECT_NEAR(from_right.p_world.x, 4.2, kTolerance);
  const PickHit from_left = pick(s, pose, ray({-10, 0, 0}, {1, 0, 0}));
  EXPECT_EQ(from_left.link, 0);
  EXPECT_NEAR(from_left.p_world.x, -0.2, kTolerance);
  // starting between links 1 and 2, looking right: link 2
  EXPECT_EQ(pick(s, pose, ray({1.5, 0, 0}, {1, 0, 0})).link, 2);
}

TEST(Pick, RotatedShapesAndPosedLinks) {
  // a box turned 45 degrees about z by its own rpy: its corner points at the viewer
  JointDesc d;
  d.name = "b";
  d.type = JointType::kRevolute;
  d.axis = {1, 0, 0};
  Shape box;
  box.type = ShapeType::kBox;
  box.size = {1, 1, 1};
  box.rpy = {0, 0, kPi / 4};
  d.link.shapes.push_back(box);
  const Skeleton s = std::move(Skeleton::create("b", {d})).value();
  Pose pose(s);
  PickHit hit = pick(s, pose, ray({0, -5, 0}, {0, 1, 0}));
  ASSERT_TRUE(hit.hit());
  EXPECT_NEAR(hit.p_world.y, -std::sqrt(0.5), kTolerance);
  // the rotated square reaches |x| + |y| <= 0.707: x = 0.6 hits (the unrotated box, half-size
  // 0.5, would miss it) and x = 0.72 misses
  EXPECT_TRUE(pick(s, pose, ray({0.6, -5, 0}, {0, 1, 0})).hit());
  EXPECT_FALSE(pick(s, pose, ray({0.72, -5, 0}, {0, 1, 0})).hit());

  // now turn the joint 90 degrees about x: the box's z axis points along -y, so the ray from -y
  // meets its +z face, 0.5 from the centre
  pose.q = {kPi / 2};
  forward_kinematics(s, pose);
  hit = pick(s, pose, ray({0, -5, 0}, {0, 1, 0}));
  ASSERT_TRUE(hit.hit());
  EXPECT_NEAR(hit.p_world.y, -0.5, kTolerance);
  // the body-frame point maps back to the world point through the pose
  expect_vec_near(point_world(pose, hit.link, hit.p_body), hit.p_world, 1e-12);
  expect_vec_near(hit.p_body, {0, 0, 0.5}, 1e-12);  // on the box's +z face, body frame
}

TEST(Pick, PixelThroughAProjectedSurfacePointFindsIt) {
  const Model chain = test::load_bundled("chain10.model");
  const Skeleton& s = chain.skeleton;
  Pose pose(s);
  std::mt19937 rng(5);
  pose.q = test::random_q(s, rng, 1.0, 0.4);
  forward_kinematics(s, pose);
  const Viewport viewport{800, 600};
  OrbitCamera camera;
  frame_bounds(camera, viewport, posed_bounds(s, pose));
  int checked = 0;
  for (int link = 1; link < s.link_count(); ++link) {
    // the middle of the capsule, on its side facing the camera
    const Vec3 mid_world = point_world(pose, link, {0, 0, 0.1});
    const Ray toward = ray(camera.eye(), mid_world - camera.eye());
    const PickHit direct = pick(s, pose, toward);
    ASSERT_TRUE(direct.hit());
    if (direct.link != link) continue;  // hidden behind another link in this pose
    const Projection proj = world_to_pixel(camera, viewport, direct.p_world);
    const PickHit hit = pick_pixel(s, pose, camera, viewport, proj.pixel);
    EXPECT_EQ(hit.link, link);
    expect_vec_near(hit.p_body, direct.p_body, 1e-9);
    ++checked;
  }
  EXPECT_GE(checked, 5);
}

}  // namespace
}  // namespace marionette
