// The catalogue of bad command lines: one case per way a value a user types can be out of bounds
// (a number beyond +-1e9, a count beyond its stated cap), or an input that is not a regular file
// of a sane size (a FIFO, a device, 257 MB), each with the one line `marionette` must print
// before it exits with 2. bad_command_lines_test.cpp runs them; the file cases are in
// bad_inputs.hpp.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace marionette::test {

struct BadCommandLine {
  std::string name;  // the test's name: "solve_pin_target_beyond_the_cap"
  // The arguments after `marionette`; {DIR} is the case's own folder, {MODELS} models/, {DATA}
  // tests/data/.
  std::string args;
  std::string message;                              // stderr, one line, {DIR} replaced too
  void (*setup)(const std::string& dir) = nullptr;  // files the case needs in {DIR}
  bool needs_headless = false;                      // render, record
  bool needs_window = false;                        // window
};

// Every case.
const std::vector<BadCommandLine>& bad_command_lines();

// Test names print as the case's name.
void PrintTo(const BadCommandLine& c, std::ostream* out);

// `text` with {DIR}, {MODELS} and {DATA} replaced.
std::string expand(const std::string& text, const std::string& dir);

}  // namespace marionette::test
