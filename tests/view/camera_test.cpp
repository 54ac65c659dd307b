#include "marionette/view/camera.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "test_models.hpp"

namespace marionette {
namespace {

constexpr double kTolerance = 1e-9;
constexpr double kPixelTolerance = 1e-7;  // pixels
const Viewport kViewport{800, 600};

void expect_vec_near(const Vec3& a, const Vec3& b, double tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

double distance_to_ray(const Ray& r, const Vec3& p) {
  const Vec3 v = p - r.origin;
  return norm(v - dot(v, r.direction) * r.direction);
}

OrbitCamera some_camera() {
  OrbitCamera c;
  c.yaw = 0.7;
  c.pitch = -0.3;
  c.distance = 4.5;
  c.target = {0.3, -1.0, 1.2};
  return c;
}

TEST(Camera, DefaultLooksAlongPlusYWithXRightAndZUp) {
  OrbitCamera c;
  c.pitch = 0.0;
  expect_vec_near(c.forward(), {0, 1, 0}, kTolerance);
  expect_vec_near(c.right(), {1, 0, 0}, kTolerance);
  expect_vec_near(c.up(), {0, 0, 1}, kTolerance);
  expect_vec_near(c.eye(), c.target - Vec3(0, c.distance, 0), kTolerance);
}

TEST(Camera, PitchRaisesTheEye) {
  OrbitCamera c;
  c.pitch = 0.5;
  EXPECT_GT(c.eye().z, c.target.z);
  EXPECT_LT(c.forward().z, 0.0);
  EXPECT_NEAR(norm(c.forward()), 1.0, kTolerance);
  EXPECT_NEAR(dot(c.forward(), c.up()), 0.0, kTolerance);
  EXPECT_NEAR(dot(c.right(), c.up()), 0.0, kTolerance);
  EXPECT_GT(c.up().z, 0.0);
}

TEST(Camera, ViewMatrixPutsTheEyeAtTheOriginLookingDownMinusZ) {
  const OrbitCamera c = some_camera();
  const Mat4 v = view_matrix(c);
  const glm::dvec4 eye = v * glm::dvec4(c.eye(), 1.0);
  const glm::dvec4 target = v * glm::dvec4(c.target, 1.0);
  expect_vec_near(Vec3(eye), {0, 0, 0}, kTolerance);
  expect_vec_near(Vec3(target), {0, 0, -c.distance}, kTolerance);
  const glm::dvec4 r = v * glm::dvec4(c.right(), 0.0);
  expect_vec_near(Vec3(r), {1, 0, 0}, kTolerance);
}

TEST(Camera, ProjectionMapsClipPlanesToMinusOneAndOne) {
  const OrbitCamera c = some_camera();
  const Mat4 p = projection_matrix(c, kViewport);
  const glm::dvec4 n = p * glm::dvec4(0, 0, -c.near_clip(), 1);
  const glm::dvec4 f = p * glm::dvec4(0, 0, -c.far_clip(), 1);
  EXPECT_NEAR(n.z / n.w, -1.0, kTolerance);
  EXPECT_NEAR(f.z / f.w, 1.0, 1e-6);
}

TEST(Camera, TargetProjectsToTheViewportCentre) {
  const OrbitCamera c = some_camera();
  const Projection p = world_to_pixel(c, kViewport, c.target);
  EXPECT_TRUE(p.in_front);
  EXPECT_NEAR(p.pixel.x, 400.0, kPixelTolerance);
  EXPECT_NEAR(p.pixel.y, 300.0, kPixelTolerance);
  EXPECT_NEAR(p.depth, c.distance, kTolerance);
}

TEST(Camera, PixelRayAndWorldToPixelAreInverse) {
  const OrbitCamera c = some_camera();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int i = 0; i < 100; ++i) {
    const Vec3 p = c.target + Vec3(u(rng), u(rng), u(rng));
    const Projection proj = world_to_pixel(c, kViewport, p);
    ASSERT_TRUE(proj.in_front);
    const Ray ray = pixel_ray(c, kViewport, proj.pixel);
    EXPECT_NEAR(norm(ray.direction), 1.0, kTolerance);
    expect_vec_near(ray.origin, c.eye(), kTolerance);
    EXPECT_LT(distance_to_ray(ray, p), 1e-9) << "point " << i;
  }
}

TEST(Camera, WorldToPixelAgreesWithTheMatrices) {
  // the renderer draws with view and projection matrices, picking uses world_to_pixel: same pixel
  const OrbitCamera c = some_camera();
  const Mat4 pv = projection_matrix(c, kViewport) * view_matrix(c);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int i = 0; i < 50; ++i) {
    const Vec3 p = c.target + Vec3(u(rng), u(rng), u(rng));
    const glm::dvec4 clip = pv * glm::dvec4(p, 1.0);
    const double px = (clip.x / clip.w + 1.0) * 0.5 * kViewport.width;
    const double py = (1.0 - clip.y / clip.w) * 0.5 * kViewport.height;
    const Projection proj = world_to_pixel(c, kViewport, p);
    EXPECT_NEAR(proj.pixel.x, px, 1e-6);
    EXPECT_NEAR(proj.pixel.y, py, 1e-6);
    EXPECT_NEAR(proj.depth, -(view_matrix(c) * glm::dvec4(p, 1.0)).z, 1e-9);
  }
}

TEST(Camera, EdgesOfTheViewportAreHalfTheFieldOfViewAway) {
  OrbitCamera c;
  const Ray top = pixel_ray(c, kViewport, {400, 0});
  EXPECT_NEAR(std::acos(dot(top.direction, c.forward())), 0.5 * c.fov_y, 1e-12);
  EXPECT_GT(dot(top.direction, c.up()), 0.0);
  const Ray left = pixel_ray(c, kViewport, {0, 300});
  EXPECT_NEAR(std::atan2(-dot(left.direction, c.right()), dot(left.direction, c.forward())),
              std::atan(std::tan(0.5 * c.fov_y) * kViewport.aspect()), 1e-12);
}

TEST(Camera, BehindTheEyeIsNotInFront) {
  const OrbitCamera c = some_camera();
  EXPECT_FALSE(world_to_pixel(c, kViewport, c.eye() - c.forward()).in_front);
  EXPECT_FALSE(world_to_pixel(c, kViewport, c.eye()).in_front);
}

TEST(Camera, WorldPerPixelMatchesAOnePixelMove) {
  const OrbitCamera c = some_camera();
  const double s = world_per_pixel(c, kViewport, c.distance);
  const Projection a = world_to_pixel(c, kViewport, c.target);
  const Projection b = world_to_pixel(c, kViewport, c.target + s * c.right());
  const Projection d = world_to_pixel(c, kViewport, c.target + 3.0 * s * c.up());
  EXPECT_NEAR(b.pixel.x - a.pixel.x, 1.0, 1e-9);
  EXPECT_NEAR(a.pixel.y - d.pixel.y, 3.0, 1e-9);  // up in the world is up (smaller y) on screen
}

TEST(Camera, IntersectPlane) {
  const Ray r{{0, 0, 0}, {0, 1, 0}};
  Vec3 hit;
  ASSERT_TRUE(intersect_plane(r, {5, 2, 7}, {0, 1, 0}, hit));
  expect_vec_near(hit, {0, 2, 0}, kTolerance);
  EXPECT_FALSE(intersect_plane(r, {0, -2, 0}, {0, 1, 0}, hit));  // behind the origin
  EXPECT_FALSE(intersect_plane(r, {0, 2, 0}, {1, 0, 0}, hit));   // parallel
}

TEST(Camera, OrbitTurnsAboutTheTargetAndClampsPitch) {
  OrbitCamera c = some_camera();
  const OrbitCamera before = c;
  orbit(c, {50, 0});
  EXPECT_GT(c.yaw, before.yaw);
  EXPECT_DOUBLE_EQ(c.pitch, before.pitch);
  EXPECT_DOUBLE_EQ(c.distance, before.distance);
  expect_vec_near(c.target, before.target, 0.0);
  EXPECT_NEAR(norm(c.eye() - c.target), c.distance, kTolerance);
  orbit(c, {0, 30});
  EXPECT_GT(c.pitch, before.pitch);  // dragging down raises the eye
  orbit(c, {0, 1e6});
  EXPECT_DOUBLE_EQ(c.pitch, OrbitCamera::kMaxPitch);
  orbit(c, {0, -1e6});
  EXPECT_DOUBLE_EQ(c.pitch, -OrbitCamera::kMaxPitch);
}

TEST(Camera, OrbitTurnsAQuarterDegreePerPixel) {
  OrbitCamera c = some_camera();
  const double yaw = c.yaw, pitch = c.pitch;
  orbit(c, {100, 0});
  EXPECT_NEAR(c.yaw - yaw, 100 * 0.25 * kPi / 180.0, 1e-12);  // 25 degrees
  orbit(c, {0, 40});
  EXPECT_NEAR(c.pitch - pitch, 40 * 0.25 * kPi / 180.0, 1e-12);
}

TEST(Camera, TheFloorPitchKeepsTheEyeAboveTheFloor) {
  OrbitCamera c;
  c.target = {0, 0, 0.5};
  c.distance = 3.0;
  const double lowest = floor_pitch(c);
  c.pitch = lowest;
  EXPECT_NEAR(c.eye().z, OrbitCamera::kFloorClearance * c.distance, 1e-12);
  // orbiting down stops there; below it, only with the floor's limit off
  c.pitch = 0.3;
  orbit(c, {0, -1e4}, floor_pitch(c));
  EXPECT_NEAR(c.pitch, lowest, 1e-12);
  EXPECT_GT(c.eye().z, 0.0);
  orbit(c, {0, -40}, -OrbitCamera::kMaxPitch);
  EXPECT_LT(c.eye().z, 0.0);
  // a camera already below rises when asked but does not sink further
  const double below = c.pitch;
  orbit(c, {0, -10}, floor_pitch(c));
  EXPECT_DOUBLE_EQ(c.pitch, below);
  EXPECT_TRUE(keep_eye_above_floor(c));
  EXPECT_NEAR(c.pitch, lowest, 1e-12);
  EXPECT_FALSE(keep_eye_above_floor(c));
}

TEST(Camera, AShiftedLensMovesTheTargetAndKeepsRaysAndProjectionsConsistent) {
  OrbitCamera c = some_camera();
  c.shift = {0.35, -0.2};
  // the target lands at ndc = shift
  const Projection t = world_to_pixel(c, kViewport, c.target);
  EXPECT_NEAR(t.pixel.x, 0.5 * (1.35) * kViewport.width, kPixelTolerance);
  EXPECT_NEAR(t.pixel.y, 0.5 * (1.0 + 0.2) * kViewport.height, kPixelTolerance);
  EXPECT_NEAR(shift_to_pixel(kViewport, t.pixel).x, c.shift.x, 1e-12);
  EXPECT_NEAR(shift_to_pixel(kViewport, t.pixel).y, c.shift.y, 1e-12);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Mat4 vp = projection_matrix(c, kViewport) * view_matrix(c);
  for (int i = 0; i < 50; ++i) {
    const Vec3 p = c.target + Vec3(u(rng), u(rng), u(rng));
    const Projection pr = world_to_pixel(c, kViewport, p);
    ASSERT_TRUE(pr.in_front);
    // the ray through the projected pixel passes through the point
    EXPECT_LT(distance_to_ray(pixel_ray(c, kViewport, pr.pixel), p), 1e-9);
    // and the GPU's matrix puts it at the same pixel
    const glm::dvec4 clip = vp * glm::dvec4(p, 1.0);
    EXPECT_NEAR(0.5 * (clip.x / clip.w + 1.0) * kViewport.width, pr.pixel.x, 1e-6);
    EXPECT_NEAR(0.5 * (1.0 - clip.y / clip.w) * kViewport.height, pr.pixel.y, 1e-6);
  }
}

TEST(Camera, ABoxFramedInARegionFitsThatRegionTightly) {
  Aabb box;
  box.add({-0.5, -0.2, 0.0});
  box.add({0.7, 0.3, 2.0});
  const PixelRect region{260.0, 0.0, 540.0, 600.0};
  constexpr double kMargin = 0.12;
  OrbitCamera c;
  frame_bounds_in(c, kViewport, region, box, kMargin);
  const PixelRect seen = projected_bounds(c, kViewport, box);
  // inside the region shrunk by the margin about its centre, touching it on one side
  const double mx = 0.5 * kMargin * region.width, my = 0.5 * kMargin * region.height;
  EXPECT_GE(seen.x, region.x + mx - 1e-6);
  EXPECT_LE(seen.x + seen.width, region.x + region.width - mx + 1e-6);
  EXPECT_GE(seen.y, region.y + my - 1e-6);
  EXPECT_LE(seen.y + seen.height, region.y + region.height - my + 1e-6);
  const double spare =
      std::min({seen.x - region.x - mx, region.x + region.width - mx - seen.x - seen.width,
                seen.y - region.y - my, region.y + region.height - my - seen.y - seen.height});
  EXPECT_NEAR(spare, 0.0, 1e-6);
  // the target, the box's centre, is at the region's centre
  const Projection centre = world_to_pixel(c, kViewport, box.center());
  EXPECT_NEAR(centre.pixel.x, region.center().x, kPixelTolerance);
  EXPECT_NEAR(centre.pixel.y, region.center().y, kPixelTolerance);
}

TEST(Camera, PixelRectsOverlapOnlyWithPositiveArea) {
  const PixelRect a{0, 0, 10, 10};
  EXPECT_TRUE(a.overlaps({5, 5, 10, 10}));
  EXPECT_FALSE(a.overlaps({10, 0, 5, 5}));  // touching edges
  EXPECT_FALSE(a.overlaps({}));
  EXPECT_DOUBLE_EQ(a.area(), 100.0);
}

TEST(Camera, PanKeepsThePointAtTheTargetUnderTheCursor) {
  OrbitCamera c = some_camera();
  const Vec3 old_target = c.target;
  pan(c, kViewport, {40, -25});
  const Projection p = world_to_pixel(c, kViewport, old_target);
  EXPECT_NEAR(p.pixel.x, 440.0, 1e-6);
  EXPECT_NEAR(p.pixel.y, 275.0, 1e-6);
}

TEST(Camera, ZoomScalesTheDistanceWithinLimits) {
  OrbitCamera c = some_camera();
  zoom(c, 1.0, 0.1, 100.0);
  EXPECT_LT(c.distance, 4.5);
  zoom(c, -2.0, 0.1, 100.0);
  EXPECT_GT(c.distance, 4.5);
  zoom(c, 1000.0, 0.1, 100.0);
  EXPECT_DOUBLE_EQ(c.distance, 0.1);
  zoom(c, -1000.0, 0.1, 100.0);
  EXPECT_DOUBLE_EQ(c.distance, 100.0);
}

// One link at the origin carrying `shape`.
Skeleton one_shape(const Shape& shape) {
  JointDesc d;
  d.name = "only";
  d.type = JointType::kFixed;
  d.link.shapes.push_back(shape);
  Result<Skeleton> s = Skeleton::create("one", {d});
  EXPECT_TRUE(s.ok()) << s.error();
  return std::move(s).value();
}

TEST(Camera, PosedBoundsAreExactForEveryPrimitive) {
  Shape box;
  box.type = ShapeType::kBox;
  box.center = {1, 0, 0};
  box.size = {2, 1, 1};
  box.rpy = {0, 0, kPi / 4};  // 45 degrees about z
  Aabb b = posed_bounds(one_shape(box), Pose(one_shape(box)));
  const double xy = (1.0 + 0.5) / std::sqrt(2.0);
  expect_vec_near(b.lo, {1 - xy, -xy, -0.5}, kTolerance);
  expect_vec_near(b.hi, {1 + xy, xy, 0.5}, kTolerance);

  Shape capsule;
  capsule.type = ShapeType::kCapsule;
  capsule.from = {0, 0, 0};
  capsule.to = {1, 0, 0};
  capsule.size = Vec3(0.1);
  b = posed_bounds(one_shape(capsule), Pose(one_shape(capsule)));
  expect_vec_near(b.lo, {-0.1, -0.1, -0.1}, kTolerance);
  expect_vec_near(b.hi, {1.1, 0.1, 0.1}, kTolerance);

  Shape cylinder = capsule;
  cylinder.type = ShapeType::kCylinder;
  cylinder.to = {1, 0, 1};  // tilted 45 degrees: the end discs reach r / sqrt(2) beyond the ends
  b = posed_bounds(one_shape(cylinder), Pose(one_shape(cylinder)));
  const double r = 0.1 / std::sqrt(2.0);
  expect_vec_near(b.lo, {-r, -0.1, -r}, kTolerance);
  expect_vec_near(b.hi, {1 + r, 0.1, 1 + r}, kTolerance);

  Shape ellipsoid;
  ellipsoid.type = ShapeType::kEllipsoid;
  ellipsoid.size = {2, 1, 0.5};
  ellipsoid.rpy = {0, 0, kPi / 2};  // semi-axis 2 now along y
  b = posed_bounds(one_shape(ellipsoid), Pose(one_shape(ellipsoid)));
  expect_vec_near(b.lo, {-1, -2, -0.5}, kTolerance);
  expect_vec_near(b.hi, {1, 2, 0.5}, kTolerance);

  Shape sphere;
  sphere.type = ShapeType::kSphere;
  sphere.center = {0, 0, 3};
  sphere.size = Vec3(0.25);
  b = posed_bounds(one_shape(sphere), Pose(one_shape(sphere)));
  expect_vec_near(b.lo, {-0.25, -0.25, 0.0}, kTolerance);  // the joint centre (origin) counts
  expect_vec_near(b.hi, {0.25, 0.25, 3.25}, kTolerance);
}

TEST(Camera, FramedBoxFitsTheViewportTightly) {
  Aabb box;
  box.add({-0.5, -0.2, 0.0});
  box.add({0.7, 0.3, 2.0});
  for (const double yaw : {0.0, 0.8, -2.0}) {
    OrbitCamera c;
    c.yaw = yaw;
    constexpr double kMargin = 0.1;
    frame_bounds(c, kViewport, box, kMargin);
    double widest = 0.0;  // the largest |ndc| over the corners
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner((k & 1) ? box.hi.x : box.lo.x, (k & 2) ? box.hi.y : box.lo.y,
                        (k & 4) ? box.hi.z : box.lo.z);
      const Projection p = world_to_pixel(c, kViewport, corner);
      ASSERT_TRUE(p.in_front);
      const double nx = std::abs(2.0 * p.pixel.x / kViewport.width - 1.0);
      const double ny = std::abs(2.0 * p.pixel.y / kViewport.height - 1.0);
      EXPECT_LE(nx, 1.0 - kMargin + 1e-9);
      EXPECT_LE(ny, 1.0 - kMargin + 1e-9);
      widest = std::max({widest, nx, ny});
    }
    EXPECT_NEAR(widest, 1.0 - kMargin, 1e-9) << "yaw " << yaw;  // tight on one side
  }
}

}  // namespace
}  // namespace marionette
