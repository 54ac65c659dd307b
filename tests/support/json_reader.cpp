#include "json_reader.hpp"

#include <cstdlib>
#include <stdexcept>

namespace marionette::test {
namespace {

class Reader {
 public:
  explicit Reader(std::string_view t) : t_(t) {}

  bool document(JsonValue& out) {
    if (!value(out)) return false;
    skip();
    return i_ == t_.size();
  }

 private:
  void skip() {
    while (i_ < t_.size() && (t_[i_] == ' ' || t_[i_] == '\n' || t_[i_] == '\t' || t_[i_] == '\r'))
      ++i_;
  }
  bool literal(std::string_view word) {
    if (t_.substr(i_, word.size()) != word) return false;
    i_ += word.size();
    return true;
  }
  bool string(std::string& out) {
    if (i_ >= t_.size() || t_[i_] != '"') return false;
    ++i_;
    while (i_ < t_.size() && t_[i_] != '"') {
      if (t_[i_] == '\\') {
        ++i_;
        if (i_ >= t_.size()) return false;
        const char c = t_[i_];
        if (c == 'n')
          out += '\n';
        else if (c == 't')
          out += '\t';
        else if (c == 'r')
          out += '\r';
        else if (c == 'u') {
          if (i_ + 4 >= t_.size()) return false;
          out += static_cast<char>(
              std::strtol(std::string(t_.substr(i_ + 1, 4)).c_str(), nullptr, 16));
          i_ += 4;
        } else
          out += c;
        ++i_;
      } else {
        out += t_[i_++];
      }
    }
    if (i_ >= t_.size()) return false;
    ++i_;
    return true;
  }
  bool value(JsonValue& out) {
    skip();
    if (i_ >= t_.size()) return false;
    const char c = t_[i_];
    if (c == '{') {
      out.kind = JsonValue::Kind::kObject;
      ++i_;
      skip();
      if (i_ < t_.size() && t_[i_] == '}') return ++i_, true;
      for (;;) {
        skip();
        std::string key;
        if (!string(key)) return false;
        skip();
        if (i_ >= t_.size() || t_[i_] != ':') return false;
        ++i_;
        JsonValue v;
        if (!value(v)) return false;
        out.object[key] = std::move(v);
        skip();
        if (i_ < t_.size() && t_[i_] == ',') {
          ++i_;
          continue;
        }
        if (i_ < t_.size() && t_[i_] == '}') return ++i_, true;
        return false;
      }
    }
    if (c == '[') {
      out.kind = JsonValue::Kind::kArray;
      ++i_;
      skip();
      if (i_ < t_.size() && t_[i_] == ']') return ++i_, true;
      for (;;) {
        JsonValue v;
        if (!value(v)) return false;
        out.array.push_back(std::move(v));
        skip();
        if (i_ < t_.size() && t_[i_] == ',') {
          ++i_;
          continue;
        }
        if (i_ < t_.size() && t_[i_] == ']') return ++i_, true;
        return false;
      }
    }
    if (c == '"') {
      out.kind = JsonValue::Kind::kString;
      return string(out.string);
    }
    if (literal("true")) return out.kind = JsonValue::Kind::kBool, out.boolean = true, true;
    if (literal("false")) return out.kind = JsonValue::Kind::kBool, out.boolean = false, true;
    if (literal("null")) return out.kind = JsonValue::Kind::kNull, true;
    const std::string rest(t_.substr(i_, 64));
    char* end = nullptr;
    out.number = std::strtod(rest.c_str(), &end);
    if (end == rest.c_str()) return false;
    out.kind = JsonValue::Kind::kNumber;
    i_ += static_cast<std::size_t>(end - rest.c_str());
    return true;
  }

  std::string_view t_;
  std::size_t i_ = 0;
};

}  // namespace

const JsonValue& JsonValue::operator[](const std::string& key) const {
  const auto it = object.find(key);
  if (it == object.end()) throw std::out_of_range("no key '" + key + "' in JSON object");
  return it->second;
}

std::vector<double> JsonValue::numbers() const {
  std::vector<double> out;
  for (const JsonValue& v : array) out.push_back(v.number);
  return out;
}

std::optional<JsonValue> parse_json(std::string_view text) {
  JsonValue v;
  if (!Reader(text).document(v)) return std::nullopt;
  return v;
}

}  // namespace marionette::test
