// Golden images of `marionette render`: every character of models/bundled.list, posed by its
// animation with a pin and the centre of mass shown, compared with tests/golden/NAME.png.
//
// To (re)generate the goldens after an intended change of the look or of a character:
//   MARIONETTE_UPDATE_GOLDENS=1 ctest --test-dir BUILD -R GoldenRender
// (see tests/golden/README.md). A character without a golden fails, saying how to make one.
#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include <cstdlib>

#include "marionette/formats/model_file.hpp"
#include "marionette/formats/model_list.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/kinematics/pose.hpp"
#include "marionette/media/image.hpp"
#include "marionette/motion/clip.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

// Small frames keep the goldens in the repository light; the framing is the window's.
constexpr const char* kGoldenSize = "400x300";
// The moment of each character's animation that is drawn, seconds.
constexpr double kGoldenTime = 1.0;
// Tolerance: llvmpipe output can change a little with the CPU's vector width or LLVM's version.
constexpr double kMaxMeanDifference = 1.0;  // mean |difference| per channel, 0..255
constexpr int kPixelThreshold = 32;         // a pixel differs if a channel differs by more
constexpr double kMaxDifferingFraction = 0.005;
// The skinned hand's pose (20 DOF, radians): wrist, then per finger spread, base, middle, tip
// (index, middle, ring, little), then the thumb's three joints: a fist half closed from the
// little finger, the index pointing, the thumb across.
constexpr const char* kSkinnedHandPose =
    "0.2,0.05,0.1,0.2,0.1,0,0.5,0.9,0.6,0.05,0.9,1.3,0.9,0.1,1.2,1.5,1.0,0.5,0.4,0.6";
// Close on the fingers, a little from the side (yaw, pitch, distance, target).
constexpr const char* kSkinnedHandCamera = "15deg,12deg,0.32,0,0,0.24";

std::vector<std::string> bundled_files() {
  std::vector<std::string> files;
  const Result<ModelList> list = load_model_list(test::models_dir() + "/bundled.list");
  if (list)
    for (const ModelListEntry& e : list->entries) files.push_back(e.file);
  return files;
}

std::string golden_path(const std::string& file) {
  return std::string(MARIONETTE_GOLDEN_DIR) + "/" + std::filesystem::path(file).stem().string() +
         ".png";
}

std::string vec(const Vec3& v) {
  return format_number(v.x) + "," + format_number(v.y) + "," + format_number(v.z);
}

// Compares the render `out` (made in `dir`, removed when it matches) with the golden image
// `golden`, or replaces the golden with it when MARIONETTE_UPDATE_GOLDENS=1.
void expect_matches_golden(const std::string& out, const std::string& golden,
                           const std::string& dir, const std::string& what) {
  Result<media::Image> image = media::read_png(out);
  ASSERT_TRUE(image.ok()) << image.error();
  const char* update = std::getenv("MARIONETTE_UPDATE_GOLDENS");
  if (update && std::string(update) == "1") {
    std::filesystem::copy_file(out, golden, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::remove_all(dir);
    GTEST_SKIP() << "wrote " << golden;
  }
  if (!std::filesystem::exists(golden)) {
    // a missing golden is a failure, not a pass: nothing would be compared
    FAIL() << "no golden image for " << what << " (" << golden
           << "); create it with MARIONETTE_UPDATE_GOLDENS=1 ctest -R GoldenRender (the render is "
              "kept in "
           << dir << ")";
  }
  Result<media::Image> expected = media::read_png(golden);
  ASSERT_TRUE(expected.ok()) << expected.error();
  const media::ImageDiff d = media::compare_images(*image, *expected, kPixelThreshold);
  ASSERT_TRUE(d.same_size) << "golden " << expected->width << "x" << expected->height;
  EXPECT_LE(d.mean_abs, kMaxMeanDifference) << what;
  EXPECT_LE(d.fraction_over, kMaxDifferingFraction) << what << ": the render is kept in " << dir;
  if (d.mean_abs <= kMaxMeanDifference && d.fraction_over <= kMaxDifferingFraction)
    std::filesystem::remove_all(dir);
}

class GoldenRender : public ::testing::TestWithParam<std::string> {};

TEST_P(GoldenRender, MatchesTheGoldenImage) {
  const std::string file = GetParam();
  const std::string model_path = test::models_dir() + "/" + file;
  Result<Model> model = load_model(model_path);
  ASSERT_TRUE(model.ok()) << model.error();
  // a pin on the last link's centre of mass, its target moved up and to the side
  const Skeleton& s = model->skeleton;
  Pose pose(s);
  sample_model_motion(*model, kGoldenTime, pose.q);
  forward_kinematics(s, pose);
  const int link = s.link_count() - 1;
  const Vec3 p_body = s.link(link).com_body;
  const double size = s.characteristic_length();
  const Vec3 target = point_world(pose, link, p_body) + Vec3(0.15, 0.0, 0.1) * size;

  const std::string dir = test::make_temp_dir("golden");
  const std::string out = dir + "/frame.png";
  const std::string command = test::marionette_exe() + " render --model " + model_path +
                              " --time " + format_number(kGoldenTime) + " --mode ik --pin " +
                              s.link(link).name + ":" + vec(p_body) + "=" + vec(target) +
                              " --com --size " + kGoldenSize + " --out " + out;
  const test::CommandResult r = test::run_command(command);
  ASSERT_EQ(r.exit_code, 0) << command << "\n" << r.err;
  EXPECT_EQ(r.err, "") << "GL errors or warnings";
  expect_matches_golden(out, golden_path(file), dir, file);
}

// The skinned hand (`render --skin`, tests/golden/hand_skin.png), seen close: fingers bent at
// different joints, so the skin's blending at the knuckles and its shading show.
TEST(GoldenRenderSkin, SkinnedHandAtAPoseMatchesTheGoldenImage) {
  const std::string model_path = test::models_dir() + "/hand.model";
  const std::string dir = test::make_temp_dir("golden_skin");
  const std::string out = dir + "/frame.png";
  const std::string command = test::marionette_exe() + " render --model " + model_path + " --q " +
                              kSkinnedHandPose + " --skin --camera " + kSkinnedHandCamera +
                              " --size " + kGoldenSize + " --out " + out;
  const test::CommandResult r = test::run_command(command);
  ASSERT_EQ(r.exit_code, 0) << command << "\n" << r.err;
  EXPECT_EQ(r.err, "") << "GL errors or warnings";
  expect_matches_golden(out, std::string(MARIONETTE_GOLDEN_DIR) + "/hand_skin.png", dir,
                        "the skinned hand");
}

// A comparison whose golden image does not exist (the render a plain grey image).
void compare_with_a_missing_golden() {
  const std::string dir = test::make_temp_dir("golden_missing");
  media::Image image(8, 8);
  ASSERT_TRUE(media::write_png(image, dir + "/frame.png").ok());
  expect_matches_golden(dir + "/frame.png", dir + "/no-such-golden.png", dir, "a test image");
  std::filesystem::remove_all(dir);
}

TEST(GoldenRenderChecks, AMissingGoldenFailsItsTest) {
  const char* update = std::getenv("MARIONETTE_UPDATE_GOLDENS");
  if (update && std::string(update) == "1") GTEST_SKIP() << "updating the goldens";
  EXPECT_FATAL_FAILURE(compare_with_a_missing_golden(), "no golden image for a test image");
}

TEST(GoldenRenderChecks, EveryBundledCharacterHasACase) {
  // GoldenRender is instantiated from models/bundled.list: an unreadable list would leave none
  EXPECT_GE(bundled_files().size(), 6u);
}

// The default view (tests/golden/default_view.png): the window's first frame as a user sees it,
// at the window's size: the character of number key 1 at rest in FK mode, framed in the part
// of the window the panel leaves free, the panel with its sections closed (`render --ui`).
TEST(GoldenRenderDefaultView, TheFirstCharacterBesideThePanelMatchesTheGoldenImage) {
  const Result<ModelList> list = load_model_list(test::models_dir() + "/bundled.list");
  ASSERT_TRUE(list.ok()) << list.error();
  ASSERT_FALSE(list->entries.empty());
  const std::string dir = test::make_temp_dir("golden_default");
  const std::string out = dir + "/frame.png";
  const std::string command = test::marionette_exe() + " render --model " + test::models_dir() +
                              "/" + list->entries.front().file + " --ui --size 800x600 --out " +
                              out;
  const test::CommandResult r = test::run_command(command);
  ASSERT_EQ(r.exit_code, 0) << command << "\n" << r.err;
  EXPECT_EQ(r.err, "") << "GL errors or warnings";
  expect_matches_golden(out, std::string(MARIONETTE_GOLDEN_DIR) + "/default_view.png", dir,
                        "the default view");
}

std::string test_name(const ::testing::TestParamInfo<std::string>& info) {
  std::string name = std::filesystem::path(info.param).stem().string();
  for (char& c : name)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Bundled, GoldenRender, ::testing::ValuesIn(bundled_files()), test_name);
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(GoldenRender);

}  // namespace
}  // namespace marionette
