#include "environment_skip.hpp"

#include <cstdlib>
#include <string_view>

namespace marionette::test {

bool in_ci() {
  const char* ci = std::getenv("CI");
  return ci && (std::string_view(ci) == "true" || std::string_view(ci) == "1");
}

::testing::TestPartResult::Type skip_result() {
  return in_ci() ? ::testing::TestPartResult::kFatalFailure : ::testing::TestPartResult::kSkip;
}

const char* skip_prefix() {
  return in_ci() ? "CI=true: this test cannot be skipped here (the CI installs what it needs): "
                 : "";
}

}  // namespace marionette::test
