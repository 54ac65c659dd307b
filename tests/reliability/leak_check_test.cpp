// LeakSanitizer is on in the sanitizer build (./dev test): a leak is found and reported. Without
// it every "no leaks" result of the suite would be vacuous, so this test fails if LSan was turned
// off (e.g. ASAN_OPTIONS=detect_leaks=0) and is skipped in builds without AddressSanitizer.
// Below it, the test harness's answer to LeakSanitizer's own crash at a command's exit.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "marionette/file_io.hpp"
#include "run_command.hpp"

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

#ifdef MARIONETTE_ASAN
// The only reference to the deliberate leak, scrambled so that LeakSanitizer's scan for pointers
// cannot find it (a leak is memory nothing points to).
constexpr std::uintptr_t kScramble = 0x5a5a5a5a5a5a5a5aULL;
volatile std::uintptr_t g_hidden = 0;

[[gnu::noinline]] void leak_a_block() {
  g_hidden = reinterpret_cast<std::uintptr_t>(std::malloc(4096)) ^ kScramble;
}
#endif

// What the stand-in commands below wrote to DIR/runs, one line per run.
std::string runs_file(const std::string& dir) {
  const Result<std::string> text = read_file(dir + "/runs");
  return text ? *text : std::string();
}

TEST(LeakSanitizer, FindsALeak) {
#ifdef MARIONETTE_ASAN
  EXPECT_EQ(__lsan_do_recoverable_leak_check(), 0) << "leaks before the deliberate one";
  leak_a_block();
  EXPECT_EQ(__lsan_do_recoverable_leak_check(), 1)
      << "LeakSanitizer missed a deliberate leak: is it off (ASAN_OPTIONS=detect_leaks=0)?";
  std::free(reinterpret_cast<void*>(g_hidden ^ kScramble));  // not a leak at exit after all
  g_hidden = 0;
#else
  GTEST_SKIP() << "built without AddressSanitizer";
#endif
}

// A command whose leak checker crashed is run again (test::run_command); a stand-in command
// prints the sanitizer's line and exits 1 until it has been run `crashes` times.
std::string crash_then_succeed(const std::string& dir, int crashes) {
  return "n=$(cat " + dir + "/runs 2>/dev/null || echo 0); n=$((n+1)); echo $n >" + dir +
         "/runs; if [ $n -le " + std::to_string(crashes) +
         " ]; then echo '==1==" + test::kLeakCheckerCrash + ".' >&2; exit 1; fi; echo ran $n";
}

TEST(LeakCheckerCrash, IsRunAgainAndTheCleanRunCounts) {
  const std::string dir = test::make_temp_dir("lsan-retry");
  const test::CommandResult r = test::run_command(crash_then_succeed(dir, 2));
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, "ran 3\n");
  EXPECT_EQ(r.err, "");
  std::filesystem::remove_all(dir);
}

TEST(LeakCheckerCrash, ThatAlwaysCrashesStillFails) {
  const std::string dir = test::make_temp_dir("lsan-retry");
  const test::CommandResult r = test::run_command(crash_then_succeed(dir, 100));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_TRUE(test::leak_checker_crashed(r));
  EXPECT_EQ(runs_file(dir), std::to_string(test::kLeakCheckerAttempts) + "\n");
  std::filesystem::remove_all(dir);
}

TEST(LeakCheckerCrash, AnOrdinaryFailureIsNotRunAgain) {
  const std::string dir = test::make_temp_dir("lsan-retry");
  const test::CommandResult r =
      test::run_command("echo x >>" + dir + "/runs; echo 'bad input' >&2; exit 2");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(runs_file(dir), "x\n");
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace marionette
