// URDF links: <link> with its <visual> elements (origin, geometry, material) and its <inertial>
// (centre of mass, mass), read into UrdfLink records in the link's own (rotated) frame; the frame
// baking (urdf_frames.cpp) turns them into shapes.
#include <string>

#include "urdf_parser.hpp"

namespace marionette::urdf {
namespace {

// Links and joints beyond this are rejected rather than built (no robot needs it).
constexpr int kMaxLinks = 100000;

}  // namespace

bool UrdfParser::parse_link(const XMLElement* e) {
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

bool UrdfParser::parse_visual(const XMLElement* v, Visual& out) {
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
    if (!required_attribute(shape, "filename", out.mesh_file)) return false;
    if (!vec3_attribute(shape, "scale", out.mesh_scale, false)) return false;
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

}  // namespace marionette::urdf
