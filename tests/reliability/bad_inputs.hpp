// The catalogue of bad input files: one case per way a model, URDF, BVH or clip file can be wrong,
// each with the one-line error its loader must give. bad_inputs_test.cpp loads them through the
// core (and PosingSession::load_model), bad_inputs_cli_test.cpp through the marionette executable.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace marionette::test {

struct BadInput {
  std::string name;       // the test's name: "model_empty"
  std::string extension;  // "model", "urdf", "bvh" or "clip" (clips are for models/arm2.model)
  std::string content;    // the file, unless `generate` makes it
  // The error after "PATH:", e.g. "1: no joints (...)". A trailing '*' matches any rest of the
  // line (for text that comes from a third-party parser).
  std::string message;
  std::string (*generate)() = nullptr;  // for the big ones, made only when that case runs

  std::string text() const { return generate ? generate() : content; }
  bool is_clip() const { return extension == "clip"; }
};

// Every case.
const std::vector<BadInput>& bad_inputs();

// Test names print as the case's name.
void PrintTo(const BadInput& input, std::ostream* out);

// Whether `error` is PATH:MESSAGE for `path` and the case's message (with its '*' rule).
bool matches(const BadInput& input, const std::string& path, const std::string& error);

}  // namespace marionette::test
