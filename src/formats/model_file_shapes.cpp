// .model shape lines: a link's box, sphere, ellipsoid, cylinder and capsule, each with its
// placement keywords (center / from, to), its size, an optional rotation and colour.
#include <string>

#include "model_file_parser.hpp"

namespace marionette::model_format {

bool parse_shape_type(std::string_view text, ShapeType& out) {
  for (ShapeType t : {ShapeType::kBox, ShapeType::kSphere, ShapeType::kEllipsoid,
                      ShapeType::kCylinder, ShapeType::kCapsule})
    if (text == shape_type_name(t)) {
      out = t;
      return true;
    }
  return false;
}

// box center X Y Z size X Y Z [rotate R P Y] [color R G B], and the like (see README)
bool Parser::parse_shape(PendingJoint& j, ShapeType type) {
  Shape s;
  s.type = type;
  s.color = j.color;
  const bool segment = type == ShapeType::kCylinder || type == ShapeType::kCapsule;
  bool have_center = false, have_size = false, have_from = false, have_to = false;
  const char* size_key = type == ShapeType::kBox         ? "size"
                         : type == ShapeType::kEllipsoid ? "radii"
                                                         : "radius";
  const std::string shape = shape_type_name(type);
  std::size_t i = 1;
  while (i < tok_.size()) {
    const std::string_view k = tok_[i++];
    const auto vec = [&](Vec3& out, bool angle, const char* what, bool& flag) {
      if (flag) return fail("duplicate " + in_quotes(k) + " in " + shape);
      flag = true;
      if (!vec3_at(i, out, angle, what)) return false;
      i += 3;
      return true;
    };
    bool dummy = false;
    if (k == "center" && !segment) {
      if (!vec(s.center, false, "a coordinate in metres", have_center)) return false;
    } else if ((k == "from" || k == "to") && segment) {
      if (!vec(k == "from" ? s.from : s.to, false, "a coordinate in metres",
               k == "from" ? have_from : have_to))
        return false;
    } else if (k == size_key && type != ShapeType::kSphere && !segment) {
      if (!vec(s.size, false, "a positive length in metres", have_size)) return false;
      if (!(s.size.x > 0 && s.size.y > 0 && s.size.z > 0))
        return fail(shape + " " + size_key + " must be positive");
      for (std::size_t k = 0; k < 3; ++k)
        if (s.size[static_cast<int>(k)] < kMinShapeSize)
          return fail(shape + " " + size_key + " must be " + std::string(kMinShapeSizeText) +
                      ", got " + in_quotes(tok_[i - 3 + k]));
    } else if (k == "radius" && (type == ShapeType::kSphere || segment)) {
      if (have_size) return fail("duplicate 'radius' in " + shape);
      have_size = true;
      if (i >= tok_.size()) return fail("expected a radius after 'radius'");
      if (!number_at(i++, s.size.x, false, "a positive radius in metres")) return false;
      if (!(s.size.x > 0.0)) return fail(shape + " radius must be positive");
      if (s.size.x < kMinShapeSize)
        return fail(shape + " radius must be " + std::string(kMinShapeSizeText) + ", got " +
                    in_quotes(tok_[i - 1]));
      s.size.y = s.size.z = s.size.x;
    } else if (k == "rotate" && (type == ShapeType::kBox || type == ShapeType::kEllipsoid)) {
      if (!vec(s.rpy, true, "an angle (radians, or degrees as 30deg)", dummy)) return false;
    } else if (k == "color") {
      if (!vec(s.color, false, "a colour component in [0, 1]", dummy)) return false;
      if (!check_color(s.color)) return false;
    } else {
      const std::string keys = segment ? "from, to, radius, color"
                               : type == ShapeType::kSphere
                                   ? "center, radius, color"
                                   : std::string("center, ") + size_key + ", rotate, color";
      return fail("unexpected " + in_quotes(k) + " in " + shape + " (expected " + keys + ")");
    }
  }
  if (segment) {
    if (!have_from || !have_to || !have_size)
      return fail(shape + " needs 'from X Y Z to X Y Z radius R'");
    if (type == ShapeType::kCylinder && s.from == s.to)
      return fail("cylinder needs two different end points");
    if (type == ShapeType::kCylinder && norm(s.to - s.from) < kMinShapeSize)
      return fail("cylinder's end points must be " + std::string(kMinShapeSizeText) + " apart");
  } else if (!have_center || !have_size) {
    return fail(shape + " needs 'center X Y Z " + size_key +
                (type == ShapeType::kSphere ? " R'" : " X Y Z'"));
  }
  j.desc.link.shapes.push_back(s);
  return true;
}

}  // namespace marionette::model_format
