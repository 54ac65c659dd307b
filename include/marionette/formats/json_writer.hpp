// A minimal streaming JSON writer for the CLI's --json output and state files.
//
// Numbers are written so they read back exactly. JSON has no infinity or NaN, and a number is
// never written as null: a non-finite value(double) makes the whole document invalid instead,
// and text() then answers with an error naming the key it was given for ("JSON: 'residual' is
// inf, not a finite number"), so a command prints that one line and exits 1 rather than a
// document that lies. The commands keep their numbers finite upstream (every number a user gives
// is within +-1e9, text.hpp), so that error means a bug. null() is only for values that are
// absent by meaning (a root joint's parent). Commas and nesting are handled by the writer; the
// caller opens and closes.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "marionette/numerics/result.hpp"

namespace marionette {

class JsonWriter {
 public:
  JsonWriter& begin_object();
  JsonWriter& end_object();
  JsonWriter& begin_array();
  JsonWriter& end_array();
  JsonWriter& key(std::string_view k);
  JsonWriter& value(double v);
  JsonWriter& value(int v);
  JsonWriter& value(bool v);
  JsonWriter& value(std::string_view v);
  JsonWriter& value(const char* v) { return value(std::string_view(v)); }
  JsonWriter& null();
  JsonWriter& numbers(std::span<const double> values);  // an array of numbers

  // The document, or the error naming the first non-finite number it was given.
  Result<std::string> text() const;
  // Whether every number given so far was finite.
  bool finite() const { return !non_finite_; }
  // The document as written so far; non-finite numbers appear in it as "NaN" or "Infinity"
  // (invalid JSON), so only text() may go to a file or a user.
  const std::string& str() const { return out_; }

 private:
  void separate();
  std::string out_;
  std::string last_key_;                   // for the error
  std::optional<std::string> non_finite_;  // "'residual' is inf"
  std::vector<bool> first_;                // per open container: nothing written in it yet
  bool after_key_ = false;
};

// s with JSON string escapes, without the quotes.
std::string json_escape(std::string_view s);

}  // namespace marionette
