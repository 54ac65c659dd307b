// The .model writer: format_model writes a Model back as .model text (numbers with enough digits
// to be read back exactly, so a save and a load give the same skeleton), save_model_file writes
// it to a file atomically.
#include "marionette/formats/model_file.hpp"

#include <cmath>
#include <sstream>

#include "marionette/formats/file_io.hpp"
#include "model_file_parser.hpp"

namespace marionette {
namespace {

void put_vec3(std::ostringstream& out, const Vec3& v) {
  out << format_number(v.x) << ' ' << format_number(v.y) << ' ' << format_number(v.z);
}

}  // namespace

std::string format_model(const Model& model) {
  const Skeleton& s = model.skeleton;
  std::ostringstream out;
  out << "marionette-model " << model_format::kFormatVersion << "\n";
  if (!s.name().empty()) out << "name " << s.name() << "\n";
  out << "density " << format_number(s.density()) << "\n";
  out << "damping " << format_number(model.damping) << "\n";
  for (int i = 0; i < s.joint_count(); ++i) {
    const Link& link = s.link(i);
    out << "\njoint " << s.joint_name(i) << ' ' << joint_type_name(s.joint_type(i)) << "\n";
    if (s.parent(i) >= 0) out << "  parent " << s.joint_name(s.parent(i)) << "\n";
    out << "  center ";
    put_vec3(out, s.center(i));
    out << "\n";
    const JointType t = s.joint_type(i);
    if (t == JointType::kRevolute || t == JointType::kPrismatic) {
      out << "  axis ";
      put_vec3(out, s.axis(i));
      out << "\n";
    }
    const int k0 = s.dof_offset(i), dofs = s.dof_count(i);
    bool limited = false, weighted = false;
    for (int k = k0; k < k0 + dofs; ++k) {
      limited = limited || s.has_limits(k);
      weighted = weighted || s.weight(k) != 1.0;
    }
    if (limited) {
      // an unlimited side of a limited joint is written as -inf / inf
      out << "  limit";
      for (int k = k0; k < k0 + dofs; ++k)
        out << ' ' << (std::isfinite(s.lower(k)) ? format_number(s.lower(k)) : "-inf") << ' '
            << (std::isfinite(s.upper(k)) ? format_number(s.upper(k)) : "inf");
      out << "\n";
    }
    if (weighted) {
      out << "  weight";
      for (int k = k0; k < k0 + dofs; ++k) out << ' ' << format_number(s.weight(k));
      out << "\n";
    }
    if (link.name != s.joint_name(i)) out << "  link " << link.name << "\n";
    if (s.mass_given(i)) out << "  mass " << format_number(link.mass) << "\n";
    if (s.com_given(i)) {
      out << "  com ";
      put_vec3(out, link.com_body);
      out << "\n";
    }
    for (const Shape& sh : link.shapes) {
      out << "  " << shape_type_name(sh.type);
      switch (sh.type) {
        case ShapeType::kCylinder:
        case ShapeType::kCapsule:
          out << " from ";
          put_vec3(out, sh.from);
          out << " to ";
          put_vec3(out, sh.to);
          out << " radius " << format_number(sh.size.x);
          break;
        case ShapeType::kSphere:
          out << " center ";
          put_vec3(out, sh.center);
          out << " radius " << format_number(sh.size.x);
          break;
        case ShapeType::kBox:
        case ShapeType::kEllipsoid:
          out << " center ";
          put_vec3(out, sh.center);
          out << (sh.type == ShapeType::kBox ? " size " : " radii ");
          put_vec3(out, sh.size);
          if (sh.rpy != Vec3(0.0)) {
            out << " rotate ";
            put_vec3(out, sh.rpy);
          }
          break;
      }
      out << " color ";
      put_vec3(out, sh.color);
      out << "\n";
    }
  }
  if (!model.animation.empty()) out << "\n";
  for (const SineTerm& t : model.animation) {
    out << "animate " << s.dof_name(t.dof) << " sine amplitude " << format_number(t.amplitude)
        << " period " << format_number(t.period);
    if (t.phase != 0.0) out << " phase " << format_number(t.phase);
    if (t.offset != 0.0) out << " offset " << format_number(t.offset);
    out << "\n";
  }
  return out.str();
}

Result<void> save_model_file(const Model& model, const std::filesystem::path& path) {
  return write_file_atomic(path, format_model(model));
}

}  // namespace marionette
