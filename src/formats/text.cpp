#include "marionette/formats/text.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <system_error>

#include "marionette/numerics/math.hpp"

namespace marionette {

std::optional<double> parse_number(std::string_view text) {
  // from_chars does not take a leading '+'; allow one as people write it
  if (!text.empty() && text.front() == '+') {
    text.remove_prefix(1);
    if (!text.empty() && (text.front() == '+' || text.front() == '-')) return std::nullopt;
  }
  if (text.empty()) return std::nullopt;
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value, std::chars_format::general);
  if (ec != std::errc() || ptr != end || !std::isfinite(value)) return std::nullopt;
  return value;
}

std::optional<double> parse_angle(std::string_view text) {
  constexpr std::string_view kDeg = "deg";
  if (text.size() > kDeg.size() && text.substr(text.size() - kDeg.size()) == kDeg) {
    const auto degrees = parse_number(text.substr(0, text.size() - kDeg.size()));
    if (!degrees) return std::nullopt;
    return *degrees * (kPi / 180.0);
  }
  return parse_number(text);
}

std::optional<int> parse_count(std::string_view text) {
  if (text.empty()) return std::nullopt;
  int value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec != std::errc() || ptr != end || value < 0 || text.front() == '-') return std::nullopt;
  return value;
}

std::optional<std::vector<double>> parse_number_list(std::string_view text, char separator,
                                                     bool angles) {
  std::vector<double> out;
  if (text.empty()) return out;
  for (;;) {
    const std::size_t cut = text.find(separator);
    const std::string_view part = text.substr(0, cut);
    const auto v = angles ? parse_angle(part) : parse_number(part);
    if (!v) return std::nullopt;
    out.push_back(*v);
    if (cut == std::string_view::npos) break;
    text.remove_prefix(cut + 1);
  }
  return out;
}

bool has_control_character(std::string_view text) {
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c < 0x20 || c == 0x7f) return true;
  }
  return false;
}

bool within_file_range(double value) {
  return std::abs(value) <= kMaxFileNumber;
}

std::vector<std::string_view> split_tokens(std::string_view line) {
  std::vector<std::string_view> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r')) ++i;
    if (i >= line.size() || line[i] == '#') break;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' &&
           line[i] != '#')
      ++i;
    tokens.push_back(line.substr(start, i - start));
  }
  return tokens;
}

namespace {

// The length of the valid UTF-8 sequence at text[i], or 0 if there is none.
std::size_t utf8_sequence_at(std::string_view text, std::size_t i) {
  const unsigned char c = static_cast<unsigned char>(text[i]);
  int extra;
  unsigned min;
  if (c < 0x80) return 1;
  if ((c & 0xE0) == 0xC0) {
    extra = 1, min = 0x80;
  } else if ((c & 0xF0) == 0xE0) {
    extra = 2, min = 0x800;
  } else if ((c & 0xF8) == 0xF0) {
    extra = 3, min = 0x10000;
  } else {
    return 0;
  }
  if (i + static_cast<std::size_t>(extra) >= text.size()) return 0;
  unsigned code = c & (0x3F >> extra);
  for (int k = 1; k <= extra; ++k) {
    const unsigned char cc = static_cast<unsigned char>(text[i + k]);
    if ((cc & 0xC0) != 0x80) return 0;
    code = (code << 6) | (cc & 0x3F);
  }
  if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return 0;
  return static_cast<std::size_t>(extra) + 1;
}

}  // namespace

std::string quoted(std::string_view text) {
  std::string out = "'";
  std::size_t i = 0;
  while (i < text.size()) {
    if (i >= kMaxQuotedBytes) {
      out += "...";
      break;
    }
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const std::size_t n = utf8_sequence_at(text, i);
    if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else if (n == 0 || c < 0x20 || c == 0x7F) {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      out += hex;
    } else {
      out.append(text.substr(i, n));
      i += n;
      continue;
    }
    ++i;
  }
  return out + "'";
}

std::string_view skip_byte_order_mark(std::string_view text) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  if (text.substr(0, kBom.size()) == kBom) text.remove_prefix(kBom.size());
  return text;
}

bool is_valid_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_sequence_at(text, i);
    if (n == 0) return false;
    i += n;
  }
  return true;
}

std::string format_number(double value) {
  // the shortest of %.15g / %.16g / %.17g that reads back to the same double
  char buffer[64];
  for (int precision : {15, 16, 17}) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
    if (std::strtod(buffer, nullptr) == value) break;
  }
  return buffer;
}

}  // namespace marionette
