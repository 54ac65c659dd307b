// The bad-input catalogue through the core: each file is refused with its one line, and a posing
// session that tries to load it keeps its character, pose and pins.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "bad_inputs.hpp"
#include "marionette/formats/clip_file.hpp"
#include "marionette/formats/model_file.hpp"
#include "marionette/session/posing_session.hpp"
#include "run_command.hpp"
#include "test_models.hpp"

#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define MARIONETTE_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define MARIONETTE_ASAN 1
#endif
#ifdef MARIONETTE_ASAN
#include <sanitizer/lsan_interface.h>
#endif

namespace marionette {
namespace {

// Generous ceilings for one load of the biggest cases (10^6 joints, tens of MB), sanitizers on:
// a loader that degrades quadratically or keeps every line blows through them by far.
constexpr double kMaxLoadSeconds = 60.0;
constexpr long kMaxPeakRssKb = 3L * 1024 * 1024;  // 3 GB

class BadInputs : public ::testing::TestWithParam<test::BadInput> {
 protected:
  void SetUp() override {
    dir_ = test::make_temp_dir("bad-input");
    path_ = dir_ + "/bad." + GetParam().extension;
    std::ofstream(path_, std::ios::binary) << GetParam().text();
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  // The loader's answer for the file, as the CLI would load it (clips for the two-link arm).
  std::string load_error() {
    if (GetParam().is_clip()) {
      const Model arm = test::load_bundled("arm2.model");
      const Result<Clip> clip = load_clip_file(path_, &arm.skeleton);
      return clip ? "(loaded)" : clip.error();
    }
    const Result<Model> model = load_model(path_);
    return model ? "(loaded)" : model.error();
  }

  std::string dir_, path_;
};

TEST_P(BadInputs, RefusedWithOneLineNamingFileAndLine) {
  const auto start = std::chrono::steady_clock::now();
  const std::string error = load_error();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(test::matches(GetParam(), path_, error))
      << "expected: " << path_ << ":" << GetParam().message << "\n     got: " << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
  EXPECT_LT(seconds, kMaxLoadSeconds);
  struct rusage usage;
  ASSERT_EQ(getrusage(RUSAGE_SELF, &usage), 0);
  EXPECT_LT(usage.ru_maxrss, kMaxPeakRssKb);
}

TEST_P(BadInputs, ASessionKeepsItsCharacterAfterAFailedLoad) {
  PosingSession session(test::load_bundled("arm2.model"), Viewport{800, 600});
  if (GetParam().is_clip()) {
    // a bad clip file (Ctrl+O) leaves the session's clip, its file and its pose as they were
    ASSERT_TRUE(session.set_q({0.4, -0.3}).ok());
    session.store_key();
    const std::vector<ClipKey> keys = session.clip().keys;
    const std::vector<double> q = session.pose().q;
    session.set_clip_path(path_);
    const Result<void> loaded = session.load_clip();
    ASSERT_FALSE(loaded.ok());
    EXPECT_TRUE(test::matches(GetParam(), path_, loaded.error())) << loaded.error();
    ASSERT_EQ(session.clip().keys.size(), keys.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
      EXPECT_EQ(session.clip().keys[i].time, keys[i].time);
      EXPECT_EQ(session.clip().keys[i].q, keys[i].q);
    }
    EXPECT_EQ(session.pose().q, q);
    return;
  }
  session.set_mode(PoseMode::kInverse);
  ASSERT_TRUE(session.set_q({0.4, -0.3}).ok());
  Pin pin;
  pin.link = session.skeleton().find_link("forearm");
  pin.target = point_world(session.pose(), pin.link, Vec3(0.3, 0, 0));
  session.add_pin(pin);
  const std::string source = session.model().source;
  const std::vector<double> q = session.pose().q;
  const Vec3 tip = session.reached(0);

  const Result<void> loaded = session.load_model(path_);
  ASSERT_FALSE(loaded.ok());
  EXPECT_TRUE(test::matches(GetParam(), path_, loaded.error())) << loaded.error();
  EXPECT_EQ(session.status(), loaded.error());
  // the same character, pose and pin as before
  EXPECT_EQ(session.model().source, source);
  EXPECT_EQ(session.skeleton().name(), "Two-link planar arm");
  EXPECT_EQ(session.skeleton().joint_count(), 3);
  EXPECT_EQ(session.mode(), PoseMode::kInverse);
  EXPECT_EQ(session.pose().q, q);
  ASSERT_EQ(session.pins().size(), 1u);
  EXPECT_EQ(session.pins()[0].target, pin.target);
  EXPECT_EQ(session.reached(0), tip);
  // and it still works
  session.update(1.0 / 60);
  EXPECT_EQ(session.skeleton().joint_count(), 3);
}

#ifdef MARIONETTE_ASAN
TEST_P(BadInputs, TheErrorPathLeaksNothing) {
  // LeakSanitizer checks the whole process at exit anyway; checking right after the load names
  // the case whose error path leaked
  (void)load_error();
  EXPECT_EQ(__lsan_do_recoverable_leak_check(), 0) << "a leak after loading " << path_;
}
#endif

INSTANTIATE_TEST_SUITE_P(Catalogue, BadInputs, ::testing::ValuesIn(test::bad_inputs()),
                         [](const ::testing::TestParamInfo<test::BadInput>& info) {
                           return info.param.name;
                         });

TEST(BadInputCatalogue, HasACaseForEveryFormat) {
  int model = 0, urdf = 0, bvh = 0, clip = 0;
  for (const test::BadInput& c : test::bad_inputs()) {
    model += c.extension == "model";
    urdf += c.extension == "urdf";
    bvh += c.extension == "bvh";
    clip += c.extension == "clip";
  }
  EXPECT_GE(model + urdf + bvh + clip, 40);
  EXPECT_GE(model, 10);
  EXPECT_GE(urdf, 10);
  EXPECT_GE(bvh, 10);
  EXPECT_GE(clip, 10);
}

}  // namespace
}  // namespace marionette
