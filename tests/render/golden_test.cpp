// Golden images of `marionette render`: every character of models/bundled.list, posed by its
// animation with a pin and the centre of mass shown, compared with tests/golden/NAME.png.
//
// To (re)generate the goldens after an intended change of the look or of a character:
//   MARIONETTE_UPDATE_GOLDENS=1 ctest --test-dir BUILD -R GoldenRender
// (see tests/golden/README.md). A character without a golden is skipped with a message saying so.
#include <gtest/gtest.h>

#include <cstdlib>

#include "image.hpp"
#include "marionette/clip.hpp"
#include "marionette/model_file.hpp"
#include "marionette/model_list.hpp"
#include "marionette/pose.hpp"
#include "marionette/text.hpp"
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
  Result<render::Image> image = render::read_png(out);
  ASSERT_TRUE(image.ok()) << image.error();

  const std::string golden = golden_path(file);
  const char* update = std::getenv("MARIONETTE_UPDATE_GOLDENS");
  if (update && std::string(update) == "1") {
    std::filesystem::copy_file(out, golden, std::filesystem::copy_options::overwrite_existing);
    std::filesystem::remove_all(dir);
    GTEST_SKIP() << "wrote " << golden;
  }
  if (!std::filesystem::exists(golden)) {
    std::filesystem::remove_all(dir);
    GTEST_SKIP() << "no golden image for " << file << " (" << golden
                 << "); create it with MARIONETTE_UPDATE_GOLDENS=1 ctest -R GoldenRender";
  }
  Result<render::Image> expected = render::read_png(golden);
  ASSERT_TRUE(expected.ok()) << expected.error();
  const render::ImageDiff d = render::compare_images(*image, *expected, kPixelThreshold);
  ASSERT_TRUE(d.same_size) << "golden " << expected->width << "x" << expected->height;
  EXPECT_LE(d.mean_abs, kMaxMeanDifference) << file;
  EXPECT_LE(d.fraction_over, kMaxDifferingFraction) << file << ": the render is kept in " << dir;
  if (d.mean_abs <= kMaxMeanDifference && d.fraction_over <= kMaxDifferingFraction)
    std::filesystem::remove_all(dir);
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
