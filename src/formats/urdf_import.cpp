// URDF import (see urdf_import.hpp for what is supported and how frames are converted).
//
// Rest world transform of every link, root to tip, with the URDF joint origin o_j = (xyz, rpy):
//   T_root = identity,  T_child = T_parent * [Rz(yaw) Ry(pitch) Rx(roll) | xyz]
// Marionette joint j (moving the child link): centre c_j = T_child.translation, axis
// u_j = T_child.rotation * axis_j (URDF axes are in the joint frame, which is the child's frame).
// A point p_link in a URDF link frame is p_body = R_link * p_link in Marionette's world-aligned
// body frame, and a shape rotated by R_visual in the link frame is rotated by R_link * R_visual.
#include "marionette/formats/urdf_import.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "marionette/formats/bone_geometry.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/formats/text.hpp"

namespace marionette {
namespace {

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

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

// Links and joints beyond this are rejected rather than built (no robot needs it).
constexpr int kMaxLinks = 100000;
// Without <marionette damping>: delta = this * L^2, L the characteristic length (delta has units
// of length^2; marionette damping-study finds about 0.005 to 0.04 L^2 for the bundled arms)
constexpr double kDampingPerSquareLength = 0.01;
// Below this, cos(pitch) is treated as 0 when turning a rotation back into roll-pitch-yaw.
constexpr double kGimbalLockCosine = 1e-9;
// Normalisation rounds for stable_unit (it settles in at most three in practice).
constexpr int kNormaliseRounds = 6;
// The colour of shapes without a material (URDF readers draw them grey).
const Vec3 kDefaultColor{0.7, 0.7, 0.7};

std::string in_quotes(std::string_view s) {
  return quoted(s);
}

// The unit vector along v that normalising again leaves bit for bit unchanged (two or three
// rounds), so an imported axis survives a save to .model and a load back exactly.
Vec3 stable_unit(Vec3 v) {
  for (int round = 0; round < kNormaliseRounds; ++round) {
    const Vec3 u = v / norm(v);
    if (u == v) break;
    v = u;
  }
  return v;
}

// Roll-pitch-yaw of a rotation, inverse of rotation_from_rpy (R = Rz(yaw) Ry(pitch) Rx(roll)).
// At pitch = +-90 degrees roll and yaw are not separable; roll is then 0.
Vec3 rpy_from_rotation(const Mat3& r) {
  // glm is column-major: r[c][k] is row k of column c
  const double r00 = r[0][0], r10 = r[0][1], r20 = r[0][2];
  const double r21 = r[1][2], r22 = r[2][2], r01 = r[1][0], r11 = r[1][1];
  const double cos_pitch = std::hypot(r00, r10);
  const double pitch = std::atan2(-r20, cos_pitch);
  if (cos_pitch < kGimbalLockCosine) return {0.0, pitch, std::atan2(-r01, r11)};
  return {std::atan2(r21, r22), pitch, std::atan2(r10, r00)};
}

enum class Geometry { kBox, kCylinder, kSphere, kMesh };

struct Visual {
  int line = 0;
  Rigid link_from_visual;
  Geometry geometry = Geometry::kBox;
  Vec3 size{0.0};  // box: full extents
  double radius = 0.0, length = 0.0;
  Vec3 color = kDefaultColor;
  bool has_color = false;  // from a material (else kDefaultColor)
};

struct UrdfLink {
  std::string name;
  int line = 0;
  std::vector<Visual> visuals;
  bool has_mass = false, has_com = false;
  double mass = 0.0;
  Vec3 com_link{0.0};
  int parent_joint = -1;
};

struct UrdfJoint {
  std::string name;
  int line = 0;
  JointType type = JointType::kFixed;
  bool limited = false;
  double lower = 0.0, upper = 0.0;
  int parent = -1, child = -1;  // link indices
  Rigid parent_from_joint;
  Vec3 axis{1, 0, 0};
  bool mimic = false;
};

struct Material {
  bool has_color = false;
  Vec3 color = kDefaultColor;
};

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

class UrdfParser {
 public:
  UrdfParser(std::string_view text, std::string_view file) : text_(text), file_(file) {}

  Result<Model> run() {
    XMLDocument doc;
    if (doc.Parse(text_.data(), text_.size()) != tinyxml2::XML_SUCCESS) {
      fail(std::max(doc.ErrorLineNum(), 1), xml_error_text(doc));
      return make_error(error_);
    }
    if (!parse_document(doc)) return make_error(error_);
    return build();
  }

 private:
  bool fail(int line, const std::string& what) {
    error_ = std::string(file_) + ":" + std::to_string(line) + ": " + what;
    return false;
  }

  // --- attributes -------------------------------------------------------------------------------

  bool required_attribute(const XMLElement* e, const char* name, std::string& out) {
    const char* v = e->Attribute(name);
    if (!v || !*v)
      return fail(e->GetLineNum(),
                  "<" + std::string(e->Name()) + "> needs a '" + name + "' attribute");
    out = v;
    return true;
  }

  // `count` whitespace-separated finite numbers from attribute `name` (left as is when absent and
  // not required).
  bool numbers_attribute(const XMLElement* e, const char* name, double* out, std::size_t count,
                         bool required) {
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
      return fail(e->GetLineNum(),
                  "expected " + expected + " in " + where + ", got " + in_quotes(v));
    for (std::size_t k = 0; k < count; ++k) {
      const auto number = parse_number(tokens[k]);
      if (!number || !within_file_range(*number))
        return fail(
            e->GetLineNum(),
            "expected " + expected + " in " + where + ", got " + in_quotes(tokens[k]) +
                (number ? " (numbers in URDF files are " + std::string(kFileNumberRange) + ")"
                        : " (numbers must be finite)"));
      out[k] = *number;
    }
    return true;
  }
  bool vec3_attribute(const XMLElement* e, const char* name, Vec3& out, bool required) {
    double v[3] = {out.x, out.y, out.z};
    if (!numbers_attribute(e, name, v, 3, required)) return false;
    out = Vec3(v[0], v[1], v[2]);
    return true;
  }
  bool number_attribute(const XMLElement* e, const char* name, double& out, bool required) {
    return numbers_attribute(e, name, &out, 1, required);
  }
  bool positive_attribute(const XMLElement* e, const char* name, double& out) {
    if (!number_attribute(e, name, out, true)) return false;
    if (!(out > 0.0))
      return fail(e->GetLineNum(), "<" + std::string(e->Name()) + " " + name +
                                       "> must be positive, got " + in_quotes(e->Attribute(name)));
    return true;
  }

  // <origin xyz rpy> of `parent` (identity when absent; both attributes default to 0)
  bool origin(const XMLElement* parent, Rigid& out) {
    out = Rigid();
    const XMLElement* o = parent->FirstChildElement("origin");
    if (!o) return true;
    Vec3 xyz(0.0), rpy(0.0);
    if (!vec3_attribute(o, "xyz", xyz, false) || !vec3_attribute(o, "rpy", rpy, false))
      return false;
    out = {rotation_from_rpy(rpy), xyz};
    return true;
  }

  // <color rgba> of a <material>; alpha is read and checked but not used
  bool color(const XMLElement* material, Material& out) {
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

  // --- document ---------------------------------------------------------------------------------

  bool parse_document(const XMLDocument& doc) {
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
    for (const XMLElement* l = robot->FirstChildElement("link"); l;
         l = l->NextSiblingElement("link"))
      for (const XMLElement* v = l->FirstChildElement("visual"); v;
           v = v->NextSiblingElement("visual"))
        if (const XMLElement* m = v->FirstChildElement("material"))
          if (m->FirstChildElement("color") && !define_material(m, false)) return false;

    for (const XMLElement* l = robot->FirstChildElement("link"); l;
         l = l->NextSiblingElement("link"))
      if (!parse_link(l)) return false;
    if (links_.empty()) return fail(robot->GetLineNum(), "expected at least one <link>");
    for (const XMLElement* j = robot->FirstChildElement("joint"); j;
         j = j->NextSiblingElement("joint"))
      if (!parse_joint(j)) return false;
    if (const XMLElement* ext = robot->FirstChildElement("marionette"))
      if (!parse_extension(ext)) return false;
    return true;
  }

  bool define_material(const XMLElement* m, bool top_level) {
    std::string name;
    if (!required_attribute(m, "name", name)) return false;
    Material mat;
    if (!color(m, mat)) return false;
    if (top_level && materials_.count(name))
      return fail(m->GetLineNum(), "duplicate material " + in_quotes(name));
    materials_.emplace(name, mat);  // a visual's own definition does not replace a top-level one
    return true;
  }

  bool parse_link(const XMLElement* e) {
    if (static_cast<int>(links_.size()) >= kMaxLinks)
      return fail(e->GetLineNum(), "too many links (at most " + std::to_string(kMaxLinks) + ")");
    UrdfLink link;
    link.line = e->GetLineNum();
    if (!required_attribute(e, "name", link.name)) return false;
    if (!is_valid_utf8(link.name)) return fail(link.line, "link name is not valid UTF-8");
    if (const std::string why = name_problem(link.name, true); !why.empty())
      return fail(link.line, "link name " + in_quotes(link.name) + " " + why);
    if (link_index_.count(link.name))
      return fail(link.line, "duplicate link name " + in_quotes(link.name));
    for (const XMLElement* v = e->FirstChildElement("visual"); v;
         v = v->NextSiblingElement("visual")) {
      Visual visual;
      if (!parse_visual(v, visual)) return false;
      link.visuals.push_back(visual);
    }
    if (const XMLElement* inertial = e->FirstChildElement("inertial")) {
      Rigid o;
      if (!origin(inertial, o)) return false;
      link.has_com = true;
      link.com_link = o.translation;
      if (const XMLElement* mass = inertial->FirstChildElement("mass")) {
        if (!number_attribute(mass, "value", link.mass, true)) return false;
        if (link.mass < 0.0)
          return fail(mass->GetLineNum(), "<mass value> must not be negative, got " +
                                              in_quotes(mass->Attribute("value")));
        link.has_mass = true;
      }
    }
    link_index_[link.name] = static_cast<int>(links_.size());
    links_.push_back(std::move(link));
    return true;
  }

  bool parse_visual(const XMLElement* v, Visual& out) {
    out.line = v->GetLineNum();
    if (!origin(v, out.link_from_visual)) return false;
    const XMLElement* g = v->FirstChildElement("geometry");
    if (!g) return fail(out.line, "<visual> needs a <geometry>");
    const XMLElement* shape = g->FirstChildElement();
    if (!shape)
      return fail(g->GetLineNum(), "<geometry> needs a <box>, <cylinder>, <sphere> or <mesh>");
    const std::string_view kind = shape->Name();
    if (kind == "box") {
      out.geometry = Geometry::kBox;
      if (!vec3_attribute(shape, "size", out.size, true)) return false;
      if (!(out.size.x > 0 && out.size.y > 0 && out.size.z > 0))
        return fail(shape->GetLineNum(),
                    "<box size> must be positive, got " + in_quotes(shape->Attribute("size")));
    } else if (kind == "cylinder") {
      out.geometry = Geometry::kCylinder;
      if (!positive_attribute(shape, "radius", out.radius) ||
          !positive_attribute(shape, "length", out.length))
        return false;
    } else if (kind == "sphere") {
      out.geometry = Geometry::kSphere;
      if (!positive_attribute(shape, "radius", out.radius)) return false;
    } else if (kind == "mesh") {
      out.geometry = Geometry::kMesh;
      std::string file;
      if (!required_attribute(shape, "filename", file)) return false;
    } else {
      return fail(shape->GetLineNum(), "unknown geometry <" + std::string(kind) +
                                           "> (expected box, cylinder, sphere or mesh)");
    }
    if (const XMLElement* m = v->FirstChildElement("material")) {
      Material own;
      if (!color(m, own)) return false;
      if (own.has_color) {
        out.color = own.color;
        out.has_color = true;
      } else {
        std::string name;
        if (!required_attribute(m, "name", name)) return false;
        const auto it = materials_.find(name);
        if (it == materials_.end())
          return fail(m->GetLineNum(), "material " + in_quotes(name) +
                                           " is not defined (expected a top-level <material "
                                           "name=...> with a <color rgba=...>)");
        out.has_color = it->second.has_color;
        if (it->second.has_color) out.color = it->second.color;
      }
    }
    return true;
  }

  bool link_reference(const XMLElement* joint, const char* which, const std::string& joint_name,
                      int& out) {
    const XMLElement* e = joint->FirstChildElement(which);
    if (!e)
      return fail(joint->GetLineNum(),
                  "joint " + in_quotes(joint_name) + " needs a <" + which + " link=\"...\"/>");
    std::string name;
    if (!required_attribute(e, "link", name)) return false;
    const auto it = link_index_.find(name);
    if (it == link_index_.end())
      return fail(e->GetLineNum(), std::string(which) + " link " + in_quotes(name) + " of joint " +
                                       in_quotes(joint_name) + " is not a <link> in this file");
    out = it->second;
    return true;
  }

  bool parse_joint(const XMLElement* e) {
    UrdfJoint j;
    j.line = e->GetLineNum();
    if (!required_attribute(e, "name", j.name)) return false;
    if (!is_valid_utf8(j.name)) return fail(j.line, "joint name is not valid UTF-8");
    if (const std::string why = name_problem(j.name, true); !why.empty())
      return fail(j.line, "joint name " + in_quotes(j.name) + " " + why);
    if (joint_index_.count(j.name))
      return fail(j.line, "duplicate joint name " + in_quotes(j.name));
    std::string type;
    if (!required_attribute(e, "type", type)) return false;
    const bool continuous = type == "continuous";
    if (type == "revolute" || continuous)
      j.type = JointType::kRevolute;
    else if (type == "prismatic")
      j.type = JointType::kPrismatic;
    else if (type == "fixed")
      j.type = JointType::kFixed;
    else if (type == "floating" || type == "planar")
      return fail(j.line, "joint type " + in_quotes(type) +
                              " is not supported (expected revolute, continuous, prismatic or "
                              "fixed)");
    else
      return fail(j.line, "unknown joint type " + in_quotes(type) +
                              " (expected revolute, continuous, prismatic or fixed)");

    // the tree: parent and child links
    if (!link_reference(e, "parent", j.name, j.parent) ||
        !link_reference(e, "child", j.name, j.child))
      return false;
    if (j.parent == j.child)
      return fail(j.line, "joint " + in_quotes(j.name) + " has link " +
                              in_quotes(links_[j.parent].name) + " as both parent and child");
    UrdfLink& child = links_[j.child];
    if (child.parent_joint >= 0) {
      const UrdfJoint& first = joints_[child.parent_joint];
      return fail(j.line, "link " + in_quotes(child.name) + " has two parents: joint " +
                              in_quotes(first.name) + " (line " + std::to_string(first.line) +
                              ") and joint " + in_quotes(j.name) + " both name it as their child");
    }

    // frame, axis, limits
    if (!origin(e, j.parent_from_joint)) return false;
    if (j.type != JointType::kFixed) {
      if (const XMLElement* axis = e->FirstChildElement("axis")) {
        if (!vec3_attribute(axis, "xyz", j.axis, true)) return false;
        if (norm(j.axis) < 1e-9)
          return fail(axis->GetLineNum(),
                      "<axis xyz> of joint " + in_quotes(j.name) + " has zero length");
      }
      const XMLElement* limit = e->FirstChildElement("limit");
      if (!continuous) {
        if (!limit)
          return fail(j.line, type + " joint " + in_quotes(j.name) +
                                  " needs a <limit lower=... upper=...> (use type continuous "
                                  "for an unlimited revolute joint)");
        // URDF: both default to 0
        if (!number_attribute(limit, "lower", j.lower, false) ||
            !number_attribute(limit, "upper", j.upper, false))
          return false;
        if (j.lower > j.upper)
          return fail(limit->GetLineNum(),
                      "<limit lower> is above <limit upper> for joint " + in_quotes(j.name));
        j.limited = true;
      }
    }
    j.mimic = e->FirstChildElement("mimic") != nullptr;
    joint_index_[j.name] = static_cast<int>(joints_.size());
    child.parent_joint = static_cast<int>(joints_.size());
    joints_.push_back(std::move(j));
    return true;
  }

  // <marionette damping> <animate joint amplitude period phase offset/> </marionette>
  bool parse_extension(const XMLElement* ext) {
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

  // --- the skeleton -----------------------------------------------------------------------------

  // Parents before children: depth first from the root, children in file order. Fails on cycles.
  bool order_links(std::vector<int>& order) {
    const int n = static_cast<int>(links_.size());
    int root = -1;
    for (int i = 0; i < n; ++i) {
      if (links_[i].parent_joint >= 0) continue;
      if (root >= 0)
        return fail(links_[i].line, "two root links, " + in_quotes(links_[root].name) + " (line " +
                                        std::to_string(links_[root].line) + ") and " +
                                        in_quotes(links_[i].name) +
                                        ": expected every link but one to be a joint's child");
      root = i;
    }
    std::vector<std::vector<int>> child_joints(static_cast<std::size_t>(n));
    for (int j = 0; j < static_cast<int>(joints_.size()); ++j)
      child_joints[joints_[j].parent].push_back(j);
    std::vector<char> seen(static_cast<std::size_t>(n), 0);
    if (root >= 0) {
      std::vector<int> stack{root};
      while (!stack.empty()) {
        const int link = stack.back();
        stack.pop_back();
        seen[link] = 1;
        order.push_back(link);
        const std::vector<int>& kids = child_joints[link];
        for (auto it = kids.rbegin(); it != kids.rend(); ++it) stack.push_back(joints_[*it].child);
      }
    }
    if (static_cast<int>(order.size()) == n) return true;

    // an unreached link has a parent chain that never reaches the root: follow it into the loop
    int link = 0;
    while (seen[link]) ++link;
    std::vector<char> on_path(static_cast<std::size_t>(n), 0);
    while (!on_path[link]) {
      on_path[link] = 1;
      link = joints_[links_[link].parent_joint].parent;
    }
    std::vector<int> cycle;  // joint indices, in file order
    int at = link;
    do {
      cycle.push_back(links_[at].parent_joint);
      at = joints_[links_[at].parent_joint].parent;
    } while (at != link);
    std::sort(cycle.begin(), cycle.end());
    std::string names;
    for (const int j : cycle) names += (names.empty() ? "" : ", ") + in_quotes(joints_[j].name);
    const int first_line = joints_[cycle.front()].line;
    return fail(first_line, "joints " + names + " form a cycle (link " +
                                in_quotes(links_[link].name) + " is its own ancestor)");
  }

  Result<Model> build() {
    std::vector<int> order;
    if (!order_links(order)) return make_error(error_);
    const int n = static_cast<int>(links_.size());
    std::vector<int> index_of(static_cast<std::size_t>(n));  // link -> Marionette joint index
    std::vector<Rigid> world_from_link(static_cast<std::size_t>(n));
    std::vector<JointDesc> descs(static_cast<std::size_t>(n));
    std::vector<int> lines(static_cast<std::size_t>(n));
    std::vector<int> mesh_only;
    std::vector<Vec3> mesh_color(static_cast<std::size_t>(n), BoneStyle().color);
    std::string mesh_links, mimic_joints;
    int mesh_count = 0;

    for (int i = 0; i < n; ++i) {
      const int l = order[i];
      const UrdfLink& link = links_[l];
      index_of[l] = i;
      JointDesc& d = descs[i];
      d.link.name = link.name;
      if (link.parent_joint < 0) {
        // the root link: a fixed joint named after it (made unique among the URDF joint names)
        d.name = link.name;
        while (joint_index_.count(d.name)) d.name += "_root";
        d.type = JointType::kFixed;
        d.parent = -1;
        lines[i] = link.line;
        world_from_link[l] = Rigid();
      } else {
        const UrdfJoint& j = joints_[link.parent_joint];
        d.name = j.name;
        d.type = j.type;
        d.parent = index_of[j.parent];
        lines[i] = j.line;
        world_from_link[l] = world_from_link[j.parent] * j.parent_from_joint;
        d.axis = stable_unit(world_from_link[l].rotation * j.axis);
        if (j.limited) {
          d.lower = {j.lower};
          d.upper = {j.upper};
        }
        if (j.mimic) mimic_joints += (mimic_joints.empty() ? "" : ", ") + in_quotes(j.name);
      }
      const Rigid& world = world_from_link[l];
      d.center = world.translation;

      // shapes, rotated into the world-aligned body frame
      bool has_mesh = false;
      for (const Visual& v : link.visuals) {
        const Mat3 rotation = world.rotation * v.link_from_visual.rotation;
        const Vec3 center = world.rotation * v.link_from_visual.translation;
        Shape s;
        s.color = v.color;
        switch (v.geometry) {
          case Geometry::kBox:
            s.type = ShapeType::kBox;
            s.center = center;
            s.size = v.size;
            s.rpy = rpy_from_rotation(rotation);
            break;
          case Geometry::kSphere:
            s.type = ShapeType::kSphere;
            s.center = center;
            s.size = Vec3(v.radius);
            break;
          case Geometry::kCylinder: {
            // URDF cylinders are centred on their origin, along its z axis
            const Vec3 half = 0.5 * v.length * rotation[2];
            s.type = ShapeType::kCylinder;
            s.from = center - half;
            s.to = center + half;
            s.size = Vec3(v.radius);
            break;
          }
          case Geometry::kMesh:
            has_mesh = true;
            ++mesh_count;
            if (v.has_color) mesh_color[i] = v.color;
            continue;
        }
        d.link.shapes.push_back(s);
      }
      if (has_mesh && d.link.shapes.empty()) {
        mesh_only.push_back(i);
        mesh_links += (mesh_links.empty() ? "" : ", ") + in_quotes(link.name);
      }

      // mass and centre of mass from <inertial>, else from the geometry
      d.mass_given = link.has_mass;
      d.link.mass = link.mass;
      d.com_given = link.has_com;
      d.link.com_body = world.rotation * link.com_link;
    }

    // meshes stand in as bones, in the mesh's colour when it has one
    for (const int i : mesh_only) {
      BoneStyle style;
      style.color = mesh_color[i];
      const int one[] = {i};
      add_bone_geometry(descs, one, style);
    }

    int failed = -1;
    Result<Skeleton> skeleton =
        Skeleton::create(name_, std::move(descs), Skeleton::kDefaultDensity, &failed);
    if (!skeleton) {
      fail(failed >= 0 ? lines[failed] : 1, skeleton.error());
      return make_error(error_);
    }
    Model model(std::move(skeleton).value());
    model.source = std::string(file_);
    const double size = model.skeleton.characteristic_length();
    model.damping = damping_given_ ? damping_ : kDampingPerSquareLength * size * size;
    for (const PendingAnimation& a : animation_) {
      SineTerm t = a.term;
      const int link = joints_[joint_index_.at(a.joint)].child;
      t.dof = model.skeleton.dof_offset(index_of[link]);
      model.animation.push_back(t);
    }
    if (mesh_count > 0)
      model.notes.push_back(std::string(file_) + ": " + std::to_string(mesh_count) +
                            " mesh visual" + (mesh_count == 1 ? "" : "s") +
                            " not loaded; links drawn only with meshes are capsules between "
                            "joints (" +
                            (mesh_links.empty() ? std::string("none") : mesh_links) + ")");
    if (!mimic_joints.empty())
      model.notes.push_back(std::string(file_) +
                            ": <mimic> ignored, these joints move on their own: " + mimic_joints);
    return model;
  }

  struct PendingAnimation {
    std::string joint;
    int line = 0;
    SineTerm term;
  };

  std::string_view text_;
  std::string_view file_;
  std::string error_;
  std::string name_;
  double damping_ = Model::kDefaultDamping;
  bool damping_given_ = false;  // <marionette damping>; else scaled to the robot's size
  std::map<std::string, Material, std::less<>> materials_;
  std::vector<UrdfLink> links_;
  std::vector<UrdfJoint> joints_;
  std::map<std::string, int, std::less<>> link_index_, joint_index_;
  std::vector<PendingAnimation> animation_;
};

}  // namespace

Result<Model> parse_urdf(std::string_view text, std::string_view file_name) {
  return UrdfParser(text, file_name).run();
}

Result<Model> load_urdf_file(const std::filesystem::path& path) {
  Result<std::string> text = read_file(path);
  if (!text) return make_error(text.error());
  return parse_urdf(*text, path.string());
}

}  // namespace marionette
