// The fuzzers' findings, replayed: every minimised input under tests/data/fuzz/TARGET/ (a crash,
// hang, leak or broken contract that a fuzz target once found, see fuzz/run.sh) and every seed of
// the target's corpus is fed through the target's checks (fuzz/fuzz_checks.hpp), which must hold.
// This runs with any compiler; the sanitizer build (./dev test) catches what the sanitizers did.
// Every target has its folder of findings: a missing or empty one fails (it would pass with
// nothing checked).
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <algorithm>
#include <filesystem>
#include <sstream>

#include "fuzz_checks.hpp"
#include "marionette/formats/file_io.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

namespace fs = std::filesystem;

// The peak memory of one target's replay, KB: the deep BVH chain took 800 MB when the exporter
// recursed with an indentation per level (quadratic output), 34 MB since.
constexpr long kMaxReplayPeakRssKb = 400L * 1024;

// Regular files under `dir` (none if it does not exist), sorted.
std::vector<fs::path> files_under(const fs::path& dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// The seeds fuzz/run.sh starts the target from: files under models/ and tests/data/ (outside
// tests/data/fuzz/) with its extensions, and fuzz/seeds/TARGET/.
std::vector<fs::path> seeds_of(const fuzz::Target& t) {
  std::vector<std::string> extensions;
  std::istringstream words(t.seed_extensions);
  for (std::string w; words >> w;) extensions.push_back("." + w);
  std::vector<fs::path> seeds;
  const fs::path data = test::test_data_dir();
  for (const fs::path& root : {fs::path(test::models_dir()), data})
    for (const fs::path& f : files_under(root)) {
      const bool regression = f.string().rfind((data / "fuzz").string(), 0) == 0;
      if (!regression && std::count(extensions.begin(), extensions.end(), f.extension()))
        seeds.push_back(f);
    }
  for (const fs::path& f : files_under(fs::path(MARIONETTE_FUZZ_DIR) / "seeds" / t.name))
    seeds.push_back(f);
  return seeds;
}

void expect_contract(const fuzz::Target& t, const std::vector<fs::path>& inputs) {
  for (const fs::path& f : inputs) {
    const Result<std::string> input = read_file(f);
    ASSERT_TRUE(input.ok()) << input.error();
    EXPECT_EQ(t.feed(*input), "") << t.name << " on " << f.string();
  }
}

class FuzzRegressions : public ::testing::TestWithParam<std::string> {
 protected:
  const fuzz::Target& target() const { return *fuzz::find_target(GetParam()); }
};

TEST_P(FuzzRegressions, EveryFindingKeepsTheContract) {
  const fs::path folder = fs::path(test::test_data_dir()) / "fuzz" / GetParam();
  const std::vector<fs::path> findings = files_under(folder);
  ASSERT_FALSE(findings.empty()) << "no regression inputs in " << folder.string()
                                 << " (every target keeps at least one)";
  expect_contract(target(), findings);
  struct rusage usage;
  ASSERT_EQ(getrusage(RUSAGE_SELF, &usage), 0);
  EXPECT_LT(usage.ru_maxrss, kMaxReplayPeakRssKb) << GetParam();
}

TEST_P(FuzzRegressions, EverySeedKeepsTheContract) {
  const std::vector<fs::path> seeds = seeds_of(target());
  EXPECT_FALSE(seeds.empty()) << "no seeds for " << GetParam();
  expect_contract(target(), seeds);
}

std::vector<std::string> target_names() {
  std::vector<std::string> names;
  for (const fuzz::Target& t : fuzz::targets()) names.emplace_back(t.name);
  return names;
}

INSTANTIATE_TEST_SUITE_P(Targets, FuzzRegressions, ::testing::ValuesIn(target_names()),
                         [](const ::testing::TestParamInfo<std::string>& info) {
                           return info.param;
                         });

TEST(FuzzChecks, CatchABrokenErrorContract) {
  // the checks themselves must be able to fail
  EXPECT_EQ(fuzz::check_error("fuzz.input:2: expected a number", "a\nb\n"), "");
  EXPECT_NE(fuzz::check_error("fuzz.input:4: past the end", "a\nb\n"), "");
  EXPECT_NE(fuzz::check_error("fuzz.input:0: line zero", "a\n"), "");
  EXPECT_NE(fuzz::check_error("other.file:1: wrong name", "a\n"), "");
  EXPECT_NE(fuzz::check_error("fuzz.input:1: two\nlines", "a\n"), "");
  EXPECT_NE(fuzz::check_error("fuzz.input:1:", "a\n"), "");
  // an unknown link is a clean one-line error of --pin
  EXPECT_EQ(fuzz::feed_cli_values(std::string("\x06", 1) + "nolink:0,0,0=0,0,0"), "");
}

}  // namespace
}  // namespace marionette
