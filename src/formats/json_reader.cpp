// Recursive descent over RFC 8259's grammar, the depth bounded by kMaxJsonDepth.
#include "marionette/formats/json_reader.hpp"

#include <charconv>
#include <cmath>

namespace marionette {
namespace {

class Reader {
 public:
  explicit Reader(std::string_view text) : text_(text) {}

  Result<JsonValue> document() {
    JsonValue v;
    skip_space();
    if (!value(v, 0)) return make_error(error_);
    skip_space();
    if (at_ < text_.size()) return make_error(at("expected the end of the document"));
    return v;
  }

 private:
  std::string at(const std::string& what) const {
    return "column " + std::to_string(at_ + 1) + ": " + what;
  }
  bool fail(const std::string& what) {
    error_ = at(what);
    return false;
  }
  void skip_space() {
    while (at_ < text_.size() &&
           (text_[at_] == ' ' || text_[at_] == '\t' || text_[at_] == '\n' || text_[at_] == '\r'))
      ++at_;
  }
  bool literal(std::string_view word) {
    if (text_.substr(at_, word.size()) != word) return false;
    at_ += word.size();
    return true;
  }

  bool value(JsonValue& v, int depth) {
    if (at_ >= text_.size()) return fail("expected a value, got the end");
    const char c = text_[at_];
    if (c == '{' || c == '[') {
      if (depth >= kMaxJsonDepth)
        return fail("nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
      return c == '{' ? object(v, depth + 1) : array(v, depth + 1);
    }
    if (c == '"') {
      v.type = JsonValue::Type::kString;
      return string(v.string);
    }
    if (literal("true")) {
      v.type = JsonValue::Type::kBool;
      v.boolean = true;
      return true;
    }
    if (literal("false")) {
      v.type = JsonValue::Type::kBool;
      return true;
    }
    if (literal("null")) return true;
    if (c == '-' || (c >= '0' && c <= '9')) return number(v);
    return fail("expected a value (an object, array, string, number, true, false or null)");
  }

  bool object(JsonValue& v, int depth) {
    v.type = JsonValue::Type::kObject;
    ++at_;  // {
    skip_space();
    if (at_ < text_.size() && text_[at_] == '}') return ++at_, true;
    for (;;) {
      skip_space();
      if (at_ >= text_.size() || text_[at_] != '"') return fail("expected a key in quotes");
      std::string key;
      const std::size_t key_at = at_;
      if (!string(key)) return false;
      if (v.find(key)) {
        at_ = key_at;
        return fail("duplicate key '" + key + "'");
      }
      skip_space();
      if (at_ >= text_.size() || text_[at_] != ':') return fail("expected ':' after the key");
      ++at_;
      skip_space();
      v.members.emplace_back(std::move(key), JsonValue{});
      if (!value(v.members.back().second, depth)) return false;
      skip_space();
      if (at_ < text_.size() && text_[at_] == ',') {
        ++at_;
        continue;
      }
      if (at_ < text_.size() && text_[at_] == '}') return ++at_, true;
      return fail("expected ',' or '}'");
    }
  }

  bool array(JsonValue& v, int depth) {
    v.type = JsonValue::Type::kArray;
    ++at_;  // [
    skip_space();
    if (at_ < text_.size() && text_[at_] == ']') return ++at_, true;
    for (;;) {
      skip_space();
      v.items.emplace_back();
      if (!value(v.items.back(), depth)) return false;
      skip_space();
      if (at_ < text_.size() && text_[at_] == ',') {
        ++at_;
        continue;
      }
      if (at_ < text_.size() && text_[at_] == ']') return ++at_, true;
      return fail("expected ',' or ']'");
    }
  }

  bool digits() {
    const std::size_t start = at_;
    while (at_ < text_.size() && text_[at_] >= '0' && text_[at_] <= '9') ++at_;
    return at_ > start;
  }

  bool number(JsonValue& v) {
    // -?(0|[1-9][0-9]*)(.[0-9]+)?([eE][+-]?[0-9]+)?
    const std::size_t start = at_;
    if (text_[at_] == '-') ++at_;
    if (at_ < text_.size() && text_[at_] == '0') {
      ++at_;
    } else if (!digits()) {
      return fail("expected a digit");
    }
    if (at_ < text_.size() && text_[at_] == '.') {
      ++at_;
      if (!digits()) return fail("expected a digit after '.'");
    }
    if (at_ < text_.size() && (text_[at_] == 'e' || text_[at_] == 'E')) {
      ++at_;
      if (at_ < text_.size() && (text_[at_] == '+' || text_[at_] == '-')) ++at_;
      if (!digits()) return fail("expected a digit in the exponent");
    }
    const std::string_view spelled = text_.substr(start, at_ - start);
    double x = 0.0;
    const auto [end, ec] = std::from_chars(spelled.data(), spelled.data() + spelled.size(), x);
    if (ec != std::errc() || end != spelled.data() + spelled.size() || !std::isfinite(x)) {
      at_ = start;
      return fail("the number " + std::string(spelled) + " is not a finite double");
    }
    v.type = JsonValue::Type::kNumber;
    v.number = x;
    return true;
  }

  void utf8(unsigned code, std::string& out) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  bool hex4(unsigned& code) {
    if (at_ + 4 > text_.size()) return fail("expected 4 hex digits after \\u");
    code = 0;
    for (int i = 0; i < 4; ++i) {
      const char h = text_[at_ + i];
      const int d = h >= '0' && h <= '9'   ? h - '0'
                    : h >= 'a' && h <= 'f' ? h - 'a' + 10
                    : h >= 'A' && h <= 'F' ? h - 'A' + 10
                                           : -1;
      if (d < 0) return fail("expected 4 hex digits after \\u");
      code = code * 16 + static_cast<unsigned>(d);
    }
    at_ += 4;
    return true;
  }

  bool string(std::string& out) {
    ++at_;  // "
    while (at_ < text_.size()) {
      const unsigned char c = static_cast<unsigned char>(text_[at_]);
      if (c == '"') return ++at_, true;
      if (c < 0x20) return fail("a control character in a string (escape it)");
      if (c != '\\') {
        out += static_cast<char>(c);
        ++at_;
        continue;
      }
      if (++at_ >= text_.size()) break;
      const char e = text_[at_++];
      switch (e) {
        case '"':
          out += '"';
          break;
        case '\\':
          out += '\\';
          break;
        case '/':
          out += '/';
          break;
        case 'b':
          out += '\b';
          break;
        case 'f':
          out += '\f';
          break;
        case 'n':
          out += '\n';
          break;
        case 'r':
          out += '\r';
          break;
        case 't':
          out += '\t';
          break;
        case 'u': {
          unsigned code = 0;
          if (!hex4(code)) return false;
          if (code >= 0xD800 && code < 0xDC00) {  // a surrogate pair
            unsigned low = 0;
            if (!literal("\\u") || !hex4(low) || low < 0xDC00 || low >= 0xE000)
              return fail("expected the low half of a surrogate pair");
            code = 0x10000 + ((code - 0xD800) << 10) + (low - 0xDC00);
          } else if (code >= 0xDC00 && code < 0xE000) {
            return fail("a lone low surrogate");
          }
          utf8(code, out);
          break;
        }
        default:
          --at_;
          return fail(std::string("unknown escape \\") + e);
      }
    }
    return fail("the string does not end (expected '\"')");
  }

  std::string_view text_;
  std::size_t at_ = 0;
  std::string error_;
};

}  // namespace

const JsonValue* JsonValue::find(std::string_view key) const {
  for (const auto& [k, v] : members)
    if (k == key) return &v;
  return nullptr;
}

const char* json_type_name(JsonValue::Type type) {
  switch (type) {
    case JsonValue::Type::kNull:
      return "null";
    case JsonValue::Type::kBool:
      return "true or false";
    case JsonValue::Type::kNumber:
      return "a number";
    case JsonValue::Type::kString:
      return "a string";
    case JsonValue::Type::kArray:
      return "an array";
    case JsonValue::Type::kObject:
      return "an object";
  }
  return "a value";
}

Result<JsonValue> parse_json(std::string_view text) {
  return Reader(text).document();
}

}  // namespace marionette
