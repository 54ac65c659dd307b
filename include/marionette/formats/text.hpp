// Strict parsing of numbers and lists from user text (command lines, model and clip files).
//
// A number is a whole token in C locale syntax ("1", "-2.5e-3"); "nan", "inf", empty tokens and
// values out of double range are rejected. Angles may carry a "deg" suffix ("90deg" = pi / 2).
// Files (models, URDF, BVH, clips) take numbers within +-kMaxFileNumber only.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace marionette {

// The largest magnitude of a number in a character or clip file: a billion (metres, kilograms,
// seconds, radians or degrees), far beyond any character, and far enough inside the double range
// that every length, mass, norm and transform computed from such numbers stays finite (1e300 is a
// double, but two of them apart overflow a distance).
inline constexpr double kMaxFileNumber = 1e9;
// How loaders say it in their errors. The command line keeps every number a user gives to the
// same cap (commandline/cli_values.hpp), so nothing computed from user input overflows.
inline constexpr std::string_view kFileNumberRange = "within +-1e9";

// The smallest size, radius or length of a shape in a file, metres (a micrometre): a smaller one
// is no visible shape (its volume, 1e-18 m^3 and below, is lost to rounding in a link's mass), and
// one near the bottom of the double range (1e-320, a denormal) breaks the geometry's maths.
inline constexpr double kMinShapeSize = 1e-6;
// How loaders say it.
inline constexpr std::string_view kMinShapeSizeText = "at least 1e-6 m";

// Whether `text` holds a control character (below 0x20, or DEL 0x7f): names in files may not,
// since a line break or a tab would end the name or the line when written back.
bool has_control_character(std::string_view text);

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

// Whether |value| <= kMaxFileNumber.
bool within_file_range(double value);

// Whitespace-separated tokens of a line, stopping at a '#' comment.
std::vector<std::string_view> split_tokens(std::string_view line);

// Whether `text` is valid UTF-8 (names in files must be).
bool is_valid_utf8(std::string_view text);

// `text` in single quotes for a one-line error message: line breaks, tabs, other control
// characters and bytes that are not UTF-8 written as \n, \r, \t, \xNN (so a message stays one
// printable line whatever a file holds), and text past kMaxQuotedBytes cut to "...".
std::string quoted(std::string_view text);
inline constexpr std::size_t kMaxQuotedBytes = 80;

// `text` without a leading UTF-8 byte order mark (some editors write one).
std::string_view skip_byte_order_mark(std::string_view text);

// The line loop of the line-based loaders (.model, .clip, .demo): calls `parse_line(line)` for
// each '\n'-separated line of `text`, counting them in `line_number` (1-based, so a loader's
// errors can name it), and stops with false at the first line it refuses. After the whole text,
// `line_number` is the last line that holds anything (not the empty rest after a final newline),
// so errors found at the end name the file's last line.
template <typename ParseLine>
bool for_each_line(std::string_view text, int& line_number, ParseLine&& parse_line) {
  for (std::size_t pos = 0; pos <= text.size();) {
    const std::size_t end = text.find('\n', pos);
    ++line_number;
    if (!parse_line(text.substr(pos, end == std::string_view::npos ? text.npos : end - pos)))
      return false;
    if (end == std::string_view::npos) break;
    pos = end + 1;
  }
  if (!text.empty() && text.back() == '\n' && line_number > 1) --line_number;
  return true;
}

// The text of `value` with enough digits to read back exactly (%.17g, shortest form kept).
std::string format_number(double value);

}  // namespace marionette
