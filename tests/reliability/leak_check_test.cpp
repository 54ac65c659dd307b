// LeakSanitizer is on in the sanitizer build (./dev test): a leak is found and reported. Without
// it every "no leaks" result of the suite would be vacuous, so this test fails if LSan was turned
// off (e.g. ASAN_OPTIONS=detect_leaks=0) and is skipped in builds without AddressSanitizer.
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>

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
  GTEST_SKIP() << "built without AddressSanitizer";
#endif
}

}  // namespace
}  // namespace marionette
