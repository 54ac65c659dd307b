// A small strict JSON reader (RFC 8259) for inputs given as JSON: one document, e.g. one line
// of `marionette solve --batch`. Strict: no NaN or Infinity, no trailing commas, no comments, no
// duplicate keys, no control characters in strings, nesting at most kMaxJsonDepth deep; numbers
// must be finite doubles. Errors are one line naming the column (1-based, in bytes).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "marionette/numerics/result.hpp"

namespace marionette {

// How deep arrays and objects may nest (the reader recurses once per level).
inline constexpr int kMaxJsonDepth = 64;

struct JsonValue {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  Type type = Type::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<JsonValue> items;                            // an array's values
  std::vector<std::pair<std::string, JsonValue>> members;  // an object's, in document order

  // The member named `key`, or nullptr (also when this is not an object).
  const JsonValue* find(std::string_view key) const;
};

// "a number", "an object", ... for messages.
const char* json_type_name(JsonValue::Type type);

// Exactly one JSON value (whitespace around it allowed), or "column 12: expected ...".
Result<JsonValue> parse_json(std::string_view text);

}  // namespace marionette
