// .model lines: the loop over the file's lines, each split into tokens (a '#' starts a comment),
// the tokens read as numbers, vectors and names with "FILE:LINE: expected ..." errors, and the
// top-level keywords (marionette-model, name, density, damping, joint, animate); a joint block's
// own lines go on to model_file_joints.cpp.
#include <string>

#include "model_file_parser.hpp"

namespace marionette::model_format {
namespace {

const char* const kTopKeywords = "marionette-model, name, density, damping, joint, animate";
const char* const kJointKeywords =
    "parent, center, axis, limit, weight, link, color, mass, com, box, sphere, ellipsoid, "
    "cylinder, capsule";

bool is_joint_keyword(std::string_view k) {
  for (const char* w : {"parent", "center", "axis", "limit", "weight", "link", "color", "mass",
                        "com", "box", "sphere", "ellipsoid", "cylinder", "capsule"})
    if (k == w) return true;
  return false;
}

}  // namespace

Result<Model> Parser::run() {
  if (!for_each_line(text_, line_, [this](std::string_view line) { return parse_line(line); }))
    return make_error(error_);
  return finish();
}

bool Parser::fail(const std::string& what) {
  error_ = std::string(file_) + ":" + std::to_string(line_) + ": " + what;
  return false;
}

bool Parser::fail_at(int line, const std::string& what) {
  line_ = line;
  return fail(what);
}

// exactly `n` values after the keyword
bool Parser::want_values(std::string_view key, std::size_t n, const char* what) {
  if (tok_.size() - 1 == n) return true;
  return fail("expected " + std::string(what) + " after " + in_quotes(key) + ", got " +
              std::to_string(tok_.size() - 1) + " value" + (tok_.size() == 2 ? "" : "s"));
}

bool Parser::number_at(std::size_t i, double& out, bool angle, const char* what) {
  const auto v = angle ? parse_angle(tok_[i]) : parse_number(tok_[i]);
  if (v && within_file_range(*v)) {
    out = *v;
    return true;
  }
  return fail("expected " + std::string(what) + ", got " + in_quotes(tok_[i]) +
              (v ? " (numbers in model files are " + std::string(kFileNumberRange) + ")" : ""));
}

bool Parser::vec3_at(std::size_t i, Vec3& out, bool angle, const char* what) {
  if (i + 3 > tok_.size())
    return fail("expected 3 numbers (" + std::string(what) + ") after " + in_quotes(tok_[i - 1]));
  for (int k = 0; k < 3; ++k)
    if (!number_at(i + static_cast<std::size_t>(k), out[k], angle, what)) return false;
  return true;
}

bool Parser::name_at(std::size_t i, std::string& out, const char* what) {
  if (!is_valid_utf8(tok_[i])) return fail(std::string(what) + " is not valid UTF-8");
  if (has_control_character(tok_[i]))
    return fail(std::string(what) + " " + in_quotes(tok_[i]) +
                " has a control character (names are printable words)");
  out = std::string(tok_[i]);
  return true;
}

bool Parser::parse_line(std::string_view line) {
  tok_ = split_tokens(line);
  if (tok_.empty()) return true;
  const std::string_view key = tok_[0];

  if (key == "marionette-model") {
    if (!want_values(key, 1, "the format version")) return false;
    const auto v = parse_count(tok_[1]);
    if (!v || *v != kFormatVersion)
      return fail("unsupported format version " + in_quotes(tok_[1]) + ", expected " +
                  std::to_string(kFormatVersion));
    return true;
  }
  if (key == "name" || key == "density" || key == "damping") {
    if (!joints_.empty()) return fail(in_quotes(key) + " must come before the first joint");
    // one of each: a second one would silently win
    int& first = header_lines_[std::string(key)];
    if (first > 0)
      return fail("a second " + in_quotes(key) + " line (the first is line " +
                  std::to_string(first) + ")");
    first = line_;
    if (key == "name") {
      if (tok_.size() < 2) return fail("expected a model name after 'name'");
      // the name is the rest of the line, comments stripped
      const std::size_t start = static_cast<std::size_t>(tok_[1].data() - line.data());
      const std::size_t stop =
          static_cast<std::size_t>(tok_.back().data() + tok_.back().size() - line.data());
      name_ = std::string(line.substr(start, stop - start));
      if (!is_valid_utf8(name_)) return fail("model name is not valid UTF-8");
      if (has_control_character(name_))
        return fail("model name " + in_quotes(name_) +
                    " has a control character (a tab, an escape, ...)");
      return true;
    }
    if (!want_values(key, 1, "one number")) return false;
    double v;
    if (!number_at(1, v, false, "a positive number")) return false;
    if (!(v > 0.0)) return fail(in_quotes(key) + " must be positive, got " + in_quotes(tok_[1]));
    (key == "density" ? density_ : damping_) = v;
    return true;
  }
  if (key == "joint") return parse_joint_header();
  if (key == "animate") return parse_animate();
  if (is_joint_keyword(key)) {
    if (joints_.empty())
      return fail(in_quotes(key) + " outside a joint (start one with 'joint NAME TYPE')");
    return parse_joint_line(joints_.back());
  }
  return fail("unknown keyword " + in_quotes(key) + " (expected one of: " + kTopKeywords + "; " +
              "inside a joint: " + kJointKeywords + ")");
}

}  // namespace marionette::model_format
