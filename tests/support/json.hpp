// JSON in tests, read with a real JSON library (nlohmann/json, Debian nlohmann-json3-dev) rather
// than the project's own code, so the documents the commands print are checked by an independent
// parser: one that refuses NaN, Infinity, trailing commas and anything else outside RFC 8259.
// Read values with .at("key") (it throws on a missing key, failing the test) and .get<T>() (it
// throws on a wrong type: a null where a number belongs fails).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string_view>

namespace marionette::test {

using Json = nlohmann::json;

// The document, or nullopt unless `text` is exactly one JSON value (whitespace around it allowed).
std::optional<Json> parse_json(std::string_view text);

}  // namespace marionette::test
