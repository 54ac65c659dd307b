// Framing a character: the default camera shows every bundled character whole, and the view bounds
// cover its motion.
#include "marionette/session/framing.hpp"

#include <gtest/gtest.h>

#include <filesystem>

#include "test_models.hpp"

namespace marionette {
namespace {

const Viewport kViewport{800, 600};

TEST(Framing, DefaultCameraShowsEveryBundledModelWhole) {
  for (const std::string& path : test::bundled_model_paths()) {
    const Model m = test::load_bundled(std::filesystem::path(path).filename().string());
    const OrbitCamera c = default_camera(m, kViewport);
    EXPECT_GT(c.distance, 0.0);
    const Aabb view = model_view_bounds(m);
    const Aabb rest = posed_bounds(m.skeleton, Pose(m.skeleton));
    // the view bounds hold the rest pose and reach the floor for standing characters
    EXPECT_LE(view.lo.x, rest.lo.x);
    EXPECT_GE(view.hi.z, rest.hi.z);
    for (int k = 0; k < 8; ++k) {
      const Vec3 corner((k & 1) ? rest.hi.x : rest.lo.x, (k & 2) ? rest.hi.y : rest.lo.y,
                        (k & 4) ? rest.hi.z : rest.lo.z);
      const Projection p = world_to_pixel(c, kViewport, corner);
      EXPECT_TRUE(p.in_front) << path;
      EXPECT_GE(p.pixel.x, 0.0) << path;
      EXPECT_LE(p.pixel.x, kViewport.width) << path;
      EXPECT_GE(p.pixel.y, 0.0) << path;
      EXPECT_LE(p.pixel.y, kViewport.height) << path;
    }
  }
}

TEST(Framing, AnimatedBoundsCoverTheMotion) {
  const Model arm = test::load_bundled("arm2.model");
  const Aabb view = model_view_bounds(arm);
  const Aabb rest = posed_bounds(arm.skeleton, Pose(arm.skeleton));
  // the arm swings up to 60 degrees above horizontal: much higher than at rest
  EXPECT_GT(view.hi.z, rest.hi.z + 0.3);
  EXPECT_EQ(view.lo.z, 0.0);
}

}  // namespace
}  // namespace marionette
