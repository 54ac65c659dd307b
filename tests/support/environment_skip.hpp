// Skipping a test because the machine lacks something (ffmpeg, Xvfb, stb, ...): a skip on a
// developer's machine, a failure under CI=true, where `./dev test` has installed everything the
// tests need, so a skip there would hide a test that never ran.
//
//   if (!program_on_path("ffmpeg")) MARIONETTE_SKIP() << "ffmpeg is not installed";
#pragma once

#include <gtest/gtest.h>

namespace marionette::test {

// Whether the environment says this is CI (CI=true, as CI services and .ci/run set it).
bool in_ci();

// The result a skip has here: a skip, or under CI=true a fatal failure.
::testing::TestPartResult::Type skip_result();

// What the message starts with: "" for a skip, else why a skip fails.
const char* skip_prefix();

}  // namespace marionette::test

// Like GTEST_SKIP(): returns from the test (or SetUp) with the message streamed after it, as a
// skip, or under CI=true as a failure.
#define MARIONETTE_SKIP()                                                                         \
  return ::testing::internal::AssertHelper(::marionette::test::skip_result(), __FILE__, __LINE__, \
                                           ::marionette::test::skip_prefix()) =                   \
             ::testing::Message()
