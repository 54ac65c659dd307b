// A small JSON reader for tests: parses a whole document into a tree of JsonValue.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace marionette::test {

struct JsonValue {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject } kind = Kind::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> array;
  std::map<std::string, JsonValue> object;

  bool is_null() const { return kind == Kind::kNull; }
  const JsonValue& operator[](const std::string& key) const;  // throws if missing
  const JsonValue& operator[](std::size_t i) const { return array.at(i); }
  bool has(const std::string& key) const { return object.count(key) != 0; }
  std::size_t size() const { return kind == Kind::kArray ? array.size() : object.size(); }
  std::vector<double> numbers() const;  // an array of numbers
};

// The parsed document, or nullopt if the text is not exactly one JSON value.
std::optional<JsonValue> parse_json(std::string_view text);

}  // namespace marionette::test
