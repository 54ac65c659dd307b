// The panel's pins line: the count always, the error only in inverse mode.
#include "marionette/ui/pin_status.hpp"

#include <gtest/gtest.h>

#include "test_models.hpp"

namespace marionette {
namespace {

TEST(PinStatus, ForwardModeHidesThePinsErrorAndInverseModeShowsIt) {
  PosingSession s(test::load_bundled("arm2.model"), {800, 600});
  EXPECT_EQ(render::pin_status_line(s), "0");
  s.set_mode(PoseMode::kInverse);
  const Vec3 tip = point_world(s.pose(), 2, {0.7, 0, 0});
  s.add_pin({2, {0.7, 0, 0}, tip + Vec3(0.0, 0.0, 0.5)});  // half a metre off
  EXPECT_EQ(render::pin_status_line(s), "1 (0 held)");
  const std::string error = render::pin_error_line(s);
  EXPECT_EQ(error.rfind("pin 1 off by 500.0 mm", 0), 0u) << error;
  s.set_mode(PoseMode::kForward);
  const std::string line = render::pin_status_line(s);
  EXPECT_EQ(line.find("error"), std::string::npos) << line;
  EXPECT_EQ(line.find("mm"), std::string::npos) << line;
  EXPECT_EQ(line.substr(0, 1), "1");
  EXPECT_EQ(render::pin_error_line(s), "");
}

}  // namespace
}  // namespace marionette
