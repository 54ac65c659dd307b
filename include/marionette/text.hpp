// Strict parsing of numbers and lists from user text (command lines, model and clip files).
//
// A number is a whole token in C locale syntax ("1", "-2.5e-3"); "nan", "inf", empty tokens and
// values out of double range are rejected. Angles may carry a "deg" suffix ("90deg" = pi / 2).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace marionette {

// The finite number the whole of `text` spells, or nullopt.
std::optional<double> parse_number(std::string_view text);

// Like parse_number, also accepting a "deg" suffix, converted to radians.
std::optional<double> parse_angle(std::string_view text);

// A whole non-negative decimal integer (no sign, no exponent) that fits in an int, or nullopt.
std::optional<int> parse_count(std::string_view text);

// Splits on `separator` and parses each part as a number; nullopt if any part fails. An empty
// text is an empty list. With angles = true each part may carry "deg".
std::optional<std::vector<double>> parse_number_list(std::string_view text, char separator = ',',
                                                     bool angles = false);

// Whitespace-separated tokens of a line, stopping at a '#' comment.
std::vector<std::string_view> split_tokens(std::string_view line);

// Whether `text` is valid UTF-8 (names in files must be).
bool is_valid_utf8(std::string_view text);

// The text of `value` with enough digits to read back exactly (%.17g, shortest form kept).
std::string format_number(double value);

}  // namespace marionette
