// URDF attributes: required names, lists of finite numbers, <origin xyz rpy> and <color rgba>,
// each failing with "FILE:LINE: ..." at the element that holds it; and which names a .model file
// can take.
#include <string>
#include <vector>

#include "urdf_parser.hpp"

namespace marionette::urdf {

// Why a URDF name cannot become a name in a .model file, or "" if it can: joint and link names
// are single words there (`one_word`), and no name may hold a '#' (a comment) or a control
// character (a line break would end the line).
std::string name_problem(const std::string& name, bool one_word) {
  for (unsigned char c : name) {
    if (c < 0x20 || c == 0x7f) return "has a control character (a line break, a tab, ...)";
    if (c == '#') return "has a '#'";
    if (one_word && c == ' ') return "has a space (names are single words)";
  }
  return "";
}

bool UrdfParser::required_attribute(const XMLElement* e, const char* name, std::string& out) {
  const char* v = e->Attribute(name);
  if (!v || !*v)
    return fail(e->GetLineNum(),
                "<" + std::string(e->Name()) + "> needs a '" + name + "' attribute");
  out = v;
  return true;
}

// `count` whitespace-separated finite numbers from attribute `name` (left as is when absent and
// not required).
bool UrdfParser::numbers_attribute(const XMLElement* e, const char* name, double* out,
                                   std::size_t count, bool required) {
  const char* v = e->Attribute(name);
  const std::string where = "<" + std::string(e->Name()) + " " + name + ">";
  if (!v) {
    if (!required) return true;
    return fail(e->GetLineNum(),
                "<" + std::string(e->Name()) + "> needs a '" + name + "' attribute");
  }
  const std::vector<std::string_view> tokens = split_tokens(v);
  const std::string expected = count == 1 ? "a number" : std::to_string(count) + " numbers";
  if (tokens.size() != count)
    return fail(e->GetLineNum(), "expected " + expected + " in " + where + ", got " + in_quotes(v));
  for (std::size_t k = 0; k < count; ++k) {
    const auto number = parse_number(tokens[k]);
    if (!number || !within_file_range(*number))
      return fail(e->GetLineNum(),
                  "expected " + expected + " in " + where + ", got " + in_quotes(tokens[k]) +
                      (number ? " (numbers in URDF files are " + std::string(kFileNumberRange) + ")"
                              : " (numbers must be finite)"));
    out[k] = *number;
  }
  return true;
}

bool UrdfParser::vec3_attribute(const XMLElement* e, const char* name, Vec3& out, bool required) {
  double v[3] = {out.x, out.y, out.z};
  if (!numbers_attribute(e, name, v, 3, required)) return false;
  out = Vec3(v[0], v[1], v[2]);
  return true;
}

bool UrdfParser::number_attribute(const XMLElement* e, const char* name, double& out,
                                  bool required) {
  return numbers_attribute(e, name, &out, 1, required);
}

bool UrdfParser::positive_attribute(const XMLElement* e, const char* name, double& out) {
  if (!number_attribute(e, name, out, true)) return false;
  if (!(out > 0.0))
    return fail(e->GetLineNum(), "<" + std::string(e->Name()) + " " + name +
                                     "> must be positive, got " + in_quotes(e->Attribute(name)));
  return true;
}

// <origin xyz rpy> of `parent` (identity when absent; both attributes default to 0)
bool UrdfParser::origin(const XMLElement* parent, Rigid& out) {
  out = Rigid();
  const XMLElement* o = parent->FirstChildElement("origin");
  if (!o) return true;
  Vec3 xyz(0.0), rpy(0.0);
  if (!vec3_attribute(o, "xyz", xyz, false) || !vec3_attribute(o, "rpy", rpy, false)) return false;
  out = {rotation_from_rpy(rpy), xyz};
  return true;
}

// <color rgba> of a <material>; alpha is read and checked but not used
bool UrdfParser::color(const XMLElement* material, Material& out) {
  const XMLElement* c = material->FirstChildElement("color");
  if (!c) return true;
  double rgba[4];
  if (!numbers_attribute(c, "rgba", rgba, 4, true)) return false;
  for (double v : rgba)
    if (v < 0.0 || v > 1.0)
      return fail(c->GetLineNum(), "expected <color rgba> components in [0, 1], got " +
                                       in_quotes(c->Attribute("rgba")));
  out.has_color = true;
  out.color = Vec3(rgba[0], rgba[1], rgba[2]);
  return true;
}

}  // namespace marionette::urdf
