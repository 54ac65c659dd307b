// The Model's forward-kinematics motion: its sine animation, or the clip it came with.
#include "marionette/formats/model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "test_models.hpp"

namespace marionette {
namespace {

TEST(Model, SineAnimationSumsItsTermsWithinTheLimits) {
  Model model(test::make_chain(JointType::kRevolute, 2));
  model.animation.push_back({0, 0.1, 0.5, 4.0, 0.0});  // 0.1 + 0.5 sin(2 pi t / 4)
  model.animation.push_back({0, 0.0, 0.2, 2.0, 0.0});  // + 0.2 sin(2 pi t / 2)
  std::vector<double> q;
  sample_animation(model, 1.0, q);
  ASSERT_EQ(q.size(), 2u);
  EXPECT_NEAR(q[0], 0.1 + 0.5 + 0.2 * std::sin(kPi), 1e-15);
  EXPECT_EQ(q[1], 0.0);  // no term: rest
}

TEST(Model, ModelMotionPlaysTheClipWhenThereIsOne) {
  Model model(test::make_chain(JointType::kPrismatic, 1));
  model.animation.push_back({0, 0.0, 0.5, 4.0, 0.0});  // 0.5 sin(2 pi t / 4)
  std::vector<double> q;
  sample_model_motion(model, 1.0, q);
  EXPECT_NEAR(q[0], 0.5, 1e-15);  // no clip: the sine animation
  Clip clip = make_clip(model.skeleton);
  set_key(clip, 0.0, {0.0});
  set_key(clip, 2.0, {0.2});
  model.clip = clip;
  sample_model_motion(model, 1.0, q);
  EXPECT_NEAR(q[0], 0.1, 1e-15);  // the clip instead, halfway between its keys
}

}  // namespace
}  // namespace marionette
