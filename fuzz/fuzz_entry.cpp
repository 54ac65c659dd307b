// The libFuzzer entry point of one target of fuzz/targets.def, chosen when it is compiled
// (MARIONETTE_FUZZ_TARGET_NAME): a broken contract aborts, so libFuzzer keeps the input.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "fuzz_checks.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const marionette::fuzz::Target* const target =
      marionette::fuzz::find_target(MARIONETTE_FUZZ_TARGET_NAME);
  if (!target) std::abort();
  const std::string problem = target->feed({reinterpret_cast<const char*>(data), size});
  if (!problem.empty()) {
    std::fprintf(stderr, "fuzz_%s: contract broken: %s\n", target->name, problem.c_str());
    std::abort();
  }
  return 0;
}
