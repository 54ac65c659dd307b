// A minimal streaming JSON writer for the CLI's --json output and state files.
//
// Numbers are written so they read back exactly (non-finite numbers, which JSON cannot hold, are
// written as null). Commas and nesting are handled by the writer; the caller opens and closes.
#pragma once

#include <span>
#include <string>
#include <string_view>
#include <vector>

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

  const std::string& str() const { return out_; }

 private:
  void separate();
  std::string out_;
  std::vector<bool> first_;  // per open container: nothing written in it yet
  bool after_key_ = false;
};

// s with JSON string escapes, without the quotes.
std::string json_escape(std::string_view s);

}  // namespace marionette
