// LeakSanitizer is on in the sanitizer build (./dev test): a leak is found and reported. Without
// it every "no leaks" result of the suite would be vacuous, so this test fails if LSan was turned
// off (e.g. ASAN_OPTIONS=detect_leaks=0) and is skipped in builds without AddressSanitizer.
// Below it, the runtime's defaults of src/sanitizer_options.cpp are checked in effect.
#include <gtest/gtest.h>

#include <unistd.h>

#include <climits>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "environment_skip.hpp"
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

TEST(LeakSanitizer, FindsALeak) {
#ifdef MARIONETTE_ASAN
  EXPECT_EQ(__lsan_do_recoverable_leak_check(), 0) << "leaks before the deliberate one";
  leak_a_block();
  EXPECT_EQ(__lsan_do_recoverable_leak_check(), 1)
      << "LeakSanitizer missed a deliberate leak: is it off (ASAN_OPTIONS=detect_leaks=0)?";
  std::free(reinterpret_cast<void*>(g_hidden ^ kScramble));  // not a leak at exit after all
  g_hidden = 0;
#else
  MARIONETTE_SKIP() << "built without AddressSanitizer";
#endif
}

// The runtime's own list of its flags (ASAN_OPTIONS=help=1), as `executable ARGS` prints it.
std::string sanitizer_flags_of(const std::string& executable, const std::string& args) {
  return test::run_command("ASAN_OPTIONS=help=1 " + executable + " " + args).err;
}

// src/sanitizer_options.cpp turns off the __tls_get_addr interceptor whose mistaken ranges crash
// LeakSanitizer's tracer at exit: in the marionette executable the tests run, and in the test
// binaries (this one stands for them; each links the same object).
TEST(LeakSanitizer, DoesNotInterceptTlsGetAddr) {
#ifdef MARIONETTE_ASAN
  const std::string flag =
      "intercept_tls_get_addr\n\t\t- Intercept __tls_get_addr. (Current Value: ";
  char self[PATH_MAX] = {};
  ASSERT_GT(readlink("/proc/self/exe", self, sizeof self - 1), 0);
  for (const std::string& flags : {sanitizer_flags_of(test::marionette_exe(), "--help"),
                                   sanitizer_flags_of(self, "--gtest_list_tests")}) {
    ASSERT_NE(flags.find(flag), std::string::npos) << flags.substr(0, 2000);
    EXPECT_EQ(flags.substr(flags.find(flag) + flag.size(), 6), "false)");
  }
#else
  MARIONETTE_SKIP() << "built without AddressSanitizer";
#endif
}

}  // namespace
}  // namespace marionette
