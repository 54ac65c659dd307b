// URDF import (see urdf_import.hpp for what is supported and how frames are converted): the
// document (<robot>, its <material> definitions, the <marionette> extension) and the parser's
// entry. The parser's other parts are listed in urdf_parser.hpp; the frame conversion's maths
// opens urdf_frames.cpp.
#include "marionette/formats/urdf_import.hpp"

#include <algorithm>
#include <string>

#include "marionette/formats/file_io.hpp"
#include "urdf_parser.hpp"

namespace marionette {
namespace urdf {
namespace {

// Short readable text for a tinyxml2 error, from its id and the element it names.
std::string xml_error_text(const XMLDocument& doc) {
  const std::string detail = doc.ErrorStr() ? doc.ErrorStr() : "";
  const std::size_t at = detail.find("XMLElement name=");
  const std::string element =
      at == std::string::npos
          ? ""
          : "<" + detail.substr(at + std::string("XMLElement name=").size()) + ">";
  switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
      return "malformed XML: expected the closing tag of " +
             (element.empty() ? std::string("an element") : element);
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
      return "malformed XML: expected attributes as name=\"value\"" +
             (element.empty() ? std::string() : " in " + element);
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
      return "malformed XML: expected an element <name ...>" +
             (element.empty() ? std::string() : " near " + element);
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
      return "empty file (expected a <robot> element)";
    case tinyxml2::XML_ERROR_PARSING:
      return "malformed XML: an element is not closed (expected its closing tag)";
    default:
      return std::string("malformed XML (") + doc.ErrorName() + ")";
  }
}

// The first element in document order that is a xacro macro, property, include, call, ...
// (<xacro:...>), or null. Iterative: a deep document does not recurse.
const XMLElement* first_xacro_element(const XMLDocument& doc) {
  const XMLElement* e = doc.RootElement();
  while (e) {
    if (std::string_view(e->Name()).rfind("xacro:", 0) == 0) return e;
    // next in document order: the first child, else the next sibling of e or of an ancestor
    if (const XMLElement* child = e->FirstChildElement()) {
      e = child;
      continue;
    }
    while (e && !e->NextSiblingElement()) {
      const tinyxml2::XMLNode* up = e->Parent();
      e = up ? up->ToElement() : nullptr;
    }
    if (e) e = e->NextSiblingElement();
  }
  return nullptr;
}

}  // namespace

Result<Model> UrdfParser::run() {
  XMLDocument doc;
  if (doc.Parse(text_.data(), text_.size()) != tinyxml2::XML_SUCCESS) {
    fail(std::max(doc.ErrorLineNum(), 1), xml_error_text(doc));
    return make_error(error_);
  }
  // unexpanded xacro would load as a robot without its macros' links and joints
  if (const XMLElement* x = first_xacro_element(doc)) {
    fail(x->GetLineNum(),
         "xacro is not URDF; run xacro first (found <" + std::string(x->Name()) + ">)");
    return make_error(error_);
  }
  if (!parse_document(doc)) return make_error(error_);
  return build();
}

bool UrdfParser::fail(int line, const std::string& what) {
  error_ = std::string(file_) + ":" + std::to_string(line) + ": " + what;
  return false;
}

bool UrdfParser::parse_document(const XMLDocument& doc) {
  const XMLElement* robot = doc.RootElement();
  if (!robot) return fail(1, "expected a <robot> element");
  if (std::string_view(robot->Name()) != "robot")
    return fail(robot->GetLineNum(),
                "expected a <robot> root element, got <" + std::string(robot->Name()) + ">");
  if (const XMLElement* extra = robot->NextSiblingElement())
    return fail(extra->GetLineNum(), "expected one <robot> element, got a second top-level <" +
                                         std::string(extra->Name()) + ">");
  if (const char* name = robot->Attribute("name")) name_ = name;
  // as a .model's `name` line reads it: without the spaces around it
  name_.erase(0, name_.find_first_not_of(' '));
  name_.erase(name_.find_last_not_of(' ') + 1);
  if (!is_valid_utf8(name_)) return fail(robot->GetLineNum(), "robot name is not valid UTF-8");
  if (const std::string why = name_problem(name_, false); !why.empty())
    return fail(robot->GetLineNum(), "robot name " + why);

  // named materials: top-level ones first, then those defined inside visuals (usable anywhere)
  for (const XMLElement* m = robot->FirstChildElement("material"); m;
       m = m->NextSiblingElement("material"))
    if (!define_material(m, true)) return false;
  for (const XMLElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
    for (const XMLElement* v = l->FirstChildElement("visual"); v;
         v = v->NextSiblingElement("visual"))
      if (const XMLElement* m = v->FirstChildElement("material"))
        if (m->FirstChildElement("color") && !define_material(m, false)) return false;

  for (const XMLElement* l = robot->FirstChildElement("link"); l; l = l->NextSiblingElement("link"))
    if (!parse_link(l)) return false;
  if (links_.empty()) return fail(robot->GetLineNum(), "expected at least one <link>");
  for (const XMLElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint"))
    if (!parse_joint(j)) return false;
  if (const XMLElement* ext = robot->FirstChildElement("marionette"))
    if (!parse_extension(ext)) return false;
  return true;
}

bool UrdfParser::define_material(const XMLElement* m, bool top_level) {
  std::string name;
  if (!required_attribute(m, "name", name)) return false;
  Material mat;
  if (!color(m, mat)) return false;
  if (top_level && materials_.count(name))
    return fail(m->GetLineNum(), "duplicate material " + in_quotes(name));
  materials_.emplace(name, mat);  // a visual's own definition does not replace a top-level one
  return true;
}

// <marionette damping> <animate joint amplitude period phase offset/> </marionette>
bool UrdfParser::parse_extension(const XMLElement* ext) {
  if (ext->Attribute("damping")) {
    if (!positive_attribute(ext, "damping", damping_)) return false;
    damping_given_ = true;
  }
  for (const XMLElement* a = ext->FirstChildElement(); a; a = a->NextSiblingElement()) {
    if (std::string_view(a->Name()) != "animate")
      return fail(a->GetLineNum(), "unknown element <" + std::string(a->Name()) +
                                       "> in <marionette> (expected <animate>)");
    PendingAnimation p;
    p.line = a->GetLineNum();
    if (!required_attribute(a, "joint", p.joint)) return false;
    const auto it = joint_index_.find(p.joint);
    if (it == joint_index_.end() || joints_[it->second].type == JointType::kFixed)
      return fail(p.line, "<animate joint> " + in_quotes(p.joint) +
                              " is not a moving <joint> in this file");
    if (!number_attribute(a, "amplitude", p.term.amplitude, true) ||
        !positive_attribute(a, "period", p.term.period) ||
        !number_attribute(a, "phase", p.term.phase, false) ||
        !number_attribute(a, "offset", p.term.offset, false))
      return false;
    animation_.push_back(p);
  }
  return true;
}

}  // namespace urdf

Result<Model> parse_urdf(std::string_view text, std::string_view file_name,
                         const LoadOptions& options) {
  return urdf::UrdfParser(text, file_name, options).run();
}

Result<Model> load_urdf_file(const std::filesystem::path& path, const LoadOptions& options) {
  Result<std::string> text = read_file(path);
  if (!text) return make_error(text.error());
  return parse_urdf(*text, path.string(), options);
}

}  // namespace marionette
