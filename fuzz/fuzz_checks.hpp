// What the fuzz targets check about one input, shared by the libFuzzer executables (fuzz/) and the
// CTest replay of their findings (tests/reliability/fuzz_regression_test.cpp), which builds with
// any compiler.
//
// The contract of every parser fed here:
//   - it returns, never crashes, hangs or leaks (the sanitizers and libFuzzer catch those);
//   - a failure is one line "fuzz.input:LINE: what was expected", LINE within the input;
//   - a success is usable: every number finite, limits ordered, forward kinematics and the centre
//     of mass finite at rest and along the model's motion, and the result written back as text
//     (format_model, format_clip, format_bvh) parses again.
#pragma once

#include <span>
#include <string>
#include <string_view>

#include "marionette/numerics/result.hpp"

namespace marionette::fuzz {

// The file name the parsers are given, so errors read "fuzz.input:LINE: ...".
inline constexpr std::string_view kInputName = "fuzz.input";

// "" if `error` is one line naming the input and a line of it, else what is wrong with it.
std::string check_error(const std::string& error, std::string_view input);

// Feeds one input; "" when the parser kept its contract, else what went wrong.
std::string feed_model_file(std::string_view input);
std::string feed_urdf(std::string_view input);
std::string feed_bvh(std::string_view input);
// A clip alone, and for a fixed skeleton with every joint type (then sampled along its keys).
std::string feed_clip_file(std::string_view input);
// The first byte picks a parser of command-line values (text.hpp numbers, angles, counts and lists;
// cli_values.hpp --q lists and --pin; options.hpp argument lists split at NUL bytes), the rest is
// its text.
std::string feed_cli_values(std::string_view input);

// Any parser `Result<T> parse(std::string_view text, std::string_view file_name)`: only the error
// contract is checked.
template <auto Parse>
std::string feed_text_parser(std::string_view input) {
  const auto result = Parse(input, kInputName);
  return result ? std::string() : check_error(result.error(), input);
}

using FeedFunction = std::string (*)(std::string_view input);

struct Target {
  const char* name;             // "model_file"
  const char* seed_extensions;  // "model"
  FeedFunction feed;
};

// Every target of fuzz/targets.def, in its order.
std::span<const Target> targets();
// The target called `name`, or nullptr.
const Target* find_target(std::string_view name);

}  // namespace marionette::fuzz
