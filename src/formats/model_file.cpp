// The .model text format: parser and writer. The format itself is documented in models/README.md.
#include "marionette/formats/model_file.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <optional>
#include <sstream>

#include "marionette/formats/bvh.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/formats/urdf_import.hpp"

namespace marionette {
namespace {

// A file with more joints than this is rejected rather than built (no character needs it, and a
// runaway generator should get a clear answer instead of minutes of work).
constexpr int kMaxJoints = 100000;
// The only format version so far.
constexpr int kFormatVersion = 1;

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

bool parse_shape_type(std::string_view text, ShapeType& out) {
  for (ShapeType t : {ShapeType::kBox, ShapeType::kSphere, ShapeType::kEllipsoid,
                      ShapeType::kCylinder, ShapeType::kCapsule})
    if (text == shape_type_name(t)) {
      out = t;
      return true;
    }
  return false;
}

std::string in_quotes(std::string_view s) {
  return quoted(s);
}

// A joint being read, with the line numbers needed for later errors.
struct PendingJoint {
  JointDesc desc;
  int line = 0;
  bool center_given = false;
  bool axis_given = false;
  bool limit_given = false;
  bool weight_given = false;
  bool link_given = false;
  Vec3 color{0.7, 0.7, 0.7};
};

class Parser {
 public:
  Parser(std::string_view text, std::string_view file)
      : text_(skip_byte_order_mark(text)), file_(file) {}

  Result<Model> run() {
    if (!for_each_line(text_, line_, [this](std::string_view line) { return parse_line(line); }))
      return make_error(error_);
    return finish();
  }

 private:
  bool fail(const std::string& what) {
    error_ = std::string(file_) + ":" + std::to_string(line_) + ": " + what;
    return false;
  }
  bool fail_at(int line, const std::string& what) {
    line_ = line;
    return fail(what);
  }

  // exactly `n` values after the keyword
  bool want_values(std::string_view key, std::size_t n, const char* what) {
    if (tok_.size() - 1 == n) return true;
    return fail("expected " + std::string(what) + " after " + in_quotes(key) + ", got " +
                std::to_string(tok_.size() - 1) + " value" + (tok_.size() == 2 ? "" : "s"));
  }
  bool number_at(std::size_t i, double& out, bool angle, const char* what) {
    const auto v = angle ? parse_angle(tok_[i]) : parse_number(tok_[i]);
    if (v && within_file_range(*v)) {
      out = *v;
      return true;
    }
    return fail("expected " + std::string(what) + ", got " + in_quotes(tok_[i]) +
                (v ? " (numbers in model files are " + std::string(kFileNumberRange) + ")" : ""));
  }
  bool vec3_at(std::size_t i, Vec3& out, bool angle, const char* what) {
    if (i + 3 > tok_.size())
      return fail("expected 3 numbers (" + std::string(what) + ") after " + in_quotes(tok_[i - 1]));
    for (int k = 0; k < 3; ++k)
      if (!number_at(i + static_cast<std::size_t>(k), out[k], angle, what)) return false;
    return true;
  }
  bool name_at(std::size_t i, std::string& out, const char* what) {
    if (!is_valid_utf8(tok_[i])) return fail(std::string(what) + " is not valid UTF-8");
    out = std::string(tok_[i]);
    return true;
  }

  bool parse_line(std::string_view line) {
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
      if (key == "name") {
        if (tok_.size() < 2) return fail("expected a model name after 'name'");
        // the name is the rest of the line, comments stripped
        const std::size_t start = static_cast<std::size_t>(tok_[1].data() - line.data());
        const std::size_t stop =
            static_cast<std::size_t>(tok_.back().data() + tok_.back().size() - line.data());
        name_ = std::string(line.substr(start, stop - start));
        if (!is_valid_utf8(name_)) return fail("model name is not valid UTF-8");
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

  bool parse_joint_header() {
    if (tok_.size() != 3) return fail("expected 'joint NAME TYPE'");
    if (static_cast<int>(joints_.size()) >= kMaxJoints)
      return fail("too many joints (at most " + std::to_string(kMaxJoints) + ")");
    PendingJoint j;
    j.line = line_;
    if (!name_at(1, j.desc.name, "joint name")) return false;
    if (index_.count(j.desc.name)) return fail("duplicate joint name " + in_quotes(j.desc.name));
    if (!parse_joint_type(tok_[2], j.desc.type))
      return fail("unknown joint type " + in_quotes(tok_[2]) +
                  " (expected revolute, prismatic, spherical, free or fixed)");
    j.desc.parent = joints_.empty() ? -1 : -2;  // -2: not given yet
    index_[j.desc.name] = static_cast<int>(joints_.size());
    joints_.push_back(std::move(j));
    return true;
  }

  bool rotational_dof(const JointDesc& d, int k) const {
    return d.type == JointType::kRevolute || d.type == JointType::kSpherical ||
           (d.type == JointType::kFree && k >= 3);
  }

  bool parse_joint_line(PendingJoint& j) {
    JointDesc& d = j.desc;
    const std::string_view key = tok_[0];
    const int dofs = joint_dof_count(d.type);
    const auto once = [&](bool& given) {
      if (given) return fail("duplicate " + in_quotes(key) + " for joint " + in_quotes(d.name));
      given = true;
      return true;
    };

    if (key == "parent") {
      if (!want_values(key, 1, "a parent joint name or 'none'")) return false;
      if (tok_[1] == "none") {
        if (joints_.size() > 1)
          return fail("only the first joint can be the root (it is " +
                      in_quotes(joints_.front().desc.name) + ")");
        return true;
      }
      if (joints_.size() == 1)
        return fail("the first joint is the root and cannot have a parent (use 'parent none')");
      if (tok_[1] == d.name)
        return fail("joint " + in_quotes(d.name) + " cannot be its own parent");
      const auto it = index_.find(std::string(tok_[1]));
      if (it == index_.end())
        return fail("parent " + in_quotes(tok_[1]) + " is not a joint defined above " +
                    in_quotes(d.name) + " (joints must come after their parent)");
      if (d.parent >= 0) return fail("duplicate 'parent' for joint " + in_quotes(d.name));
      d.parent = it->second;
      return true;
    }
    if (key == "center") {
      if (!once(j.center_given)) return false;
      if (!want_values(key, 3, "3 numbers x y z")) return false;
      return vec3_at(1, d.center, false, "a coordinate in metres");
    }
    if (key == "axis") {
      if (d.type != JointType::kRevolute && d.type != JointType::kPrismatic)
        return fail("a " + std::string(joint_type_name(d.type)) + " joint has no axis");
      if (!once(j.axis_given)) return false;
      if (!want_values(key, 3, "3 numbers x y z")) return false;
      if (!vec3_at(1, d.axis, false, "an axis component")) return false;
      if (norm(d.axis) < 1e-9) return fail("axis has zero length");
      return true;
    }
    if (key == "limit") {
      if (dofs == 0) return fail("a fixed joint has no limits");
      if (!once(j.limit_given)) return false;
      const std::size_t want = 2 * static_cast<std::size_t>(dofs);
      if (!want_values(key, want,
                       dofs == 1
                           ? "2 numbers (lower upper)"
                           : (std::to_string(want) + " numbers (lower upper per DOF)").c_str()))
        return false;
      d.lower.resize(static_cast<std::size_t>(dofs));
      d.upper.resize(static_cast<std::size_t>(dofs));
      for (int k = 0; k < dofs; ++k) {
        const bool angle = rotational_dof(d, k);
        const char* what = angle ? "an angle (radians, or degrees as 30deg)" : "a length in metres";
        // "-inf" / "inf" leave one side of a DOF unlimited
        const std::size_t lo = 1 + 2 * static_cast<std::size_t>(k), hi = lo + 1;
        if (tok_[lo] == "-inf")
          d.lower[k] = -std::numeric_limits<double>::infinity();
        else if (!number_at(lo, d.lower[k], angle, what))
          return false;
        if (tok_[hi] == "inf")
          d.upper[k] = std::numeric_limits<double>::infinity();
        else if (!number_at(hi, d.upper[k], angle, what))
          return false;
        if (d.lower[k] > d.upper[k])
          return fail("lower limit " + in_quotes(tok_[1 + 2 * k]) + " is above upper limit " +
                      in_quotes(tok_[2 + 2 * k]));
      }
      return true;
    }
    if (key == "weight") {
      if (dofs == 0) return fail("a fixed joint has no weight");
      if (!once(j.weight_given)) return false;
      if (!want_values(key, static_cast<std::size_t>(dofs),
                       dofs == 1 ? "one number" : (std::to_string(dofs) + " numbers").c_str()))
        return false;
      d.weights.resize(static_cast<std::size_t>(dofs));
      for (int k = 0; k < dofs; ++k) {
        if (!number_at(1 + static_cast<std::size_t>(k), d.weights[k], false, "a positive weight"))
          return false;
        if (!(d.weights[k] > 0.0))
          return fail("weight must be positive, got " + in_quotes(tok_[1 + k]));
      }
      return true;
    }
    if (key == "link") {
      if (!once(j.link_given)) return false;
      if (!want_values(key, 1, "a link name")) return false;
      if (!name_at(1, d.link.name, "link name")) return false;
      for (const PendingJoint& other : joints_)
        if (&other != &j && other.desc.link.name == d.link.name)
          return fail("duplicate link name " + in_quotes(d.link.name));
      return true;
    }
    if (key == "color") {
      if (!want_values(key, 3, "3 numbers r g b in [0, 1]")) return false;
      if (!vec3_at(1, j.color, false, "a colour component in [0, 1]")) return false;
      return check_color(j.color);
    }
    if (key == "mass") {
      if (!once(d.mass_given)) return false;
      if (!want_values(key, 1, "the mass in kg")) return false;
      if (!number_at(1, d.link.mass, false, "a mass in kg")) return false;
      if (d.link.mass < 0.0) return fail("mass must not be negative, got " + in_quotes(tok_[1]));
      return true;
    }
    if (key == "com") {
      if (!once(d.com_given)) return false;
      if (!want_values(key, 3, "3 numbers x y z")) return false;
      return vec3_at(1, d.link.com_body, false, "a coordinate in metres");
    }
    ShapeType type;
    if (parse_shape_type(key, type)) return parse_shape(j, type);
    return fail("unknown keyword " + in_quotes(key));
  }

  bool check_color(const Vec3& c) {
    for (int k = 0; k < 3; ++k)
      if (c[k] < 0.0 || c[k] > 1.0) return fail("colour components must be in [0, 1]");
    return true;
  }

  // box center X Y Z size X Y Z [rotate R P Y] [color R G B], and the like (see README)
  bool parse_shape(PendingJoint& j, ShapeType type) {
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
      } else if (k == "radius" && (type == ShapeType::kSphere || segment)) {
        if (have_size) return fail("duplicate 'radius' in " + shape);
        have_size = true;
        if (i >= tok_.size()) return fail("expected a radius after 'radius'");
        if (!number_at(i++, s.size.x, false, "a positive radius in metres")) return false;
        if (!(s.size.x > 0.0)) return fail(shape + " radius must be positive");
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
    } else if (!have_center || !have_size) {
      return fail(shape + " needs 'center X Y Z " + size_key +
                  (type == ShapeType::kSphere ? " R'" : " X Y Z'"));
    }
    j.desc.link.shapes.push_back(s);
    return true;
  }

  // animate DOF sine amplitude A period P [phase PH] [offset O]
  bool parse_animate() {
    if (tok_.size() < 3 || tok_[2] != "sine")
      return fail("expected 'animate DOF sine amplitude A period P [phase PH] [offset O]'");
    const std::string dof_name(tok_[1]);
    // DOF names: a 1-DOF joint's name, or joint.x / .y / .z, joint.tx ... .rz
    int joint = -1, local = 0;
    const auto it = index_.find(dof_name);
    if (it != index_.end()) {
      joint = it->second;
      if (joint_dof_count(joints_[joint].desc.type) != 1)
        return fail("joint " + in_quotes(dof_name) + " has " +
                    std::to_string(joint_dof_count(joints_[joint].desc.type)) +
                    " DOF: name one as " + dof_name + ".x (spherical) or .tx/.rx (free)");
    } else {
      const std::size_t dot_at = dof_name.rfind('.');
      if (dot_at != std::string::npos) {
        const auto jt = index_.find(dof_name.substr(0, dot_at));
        const std::string suffix = dof_name.substr(dot_at + 1);
        if (jt != index_.end()) {
          const JointType t = joints_[jt->second].desc.type;
          const char* const spherical[] = {"x", "y", "z"};
          const char* const free_names[] = {"tx", "ty", "tz", "rx", "ry", "rz"};
          if (t == JointType::kSpherical)
            for (int k = 0; k < 3; ++k)
              if (suffix == spherical[k]) joint = jt->second, local = k;
          if (t == JointType::kFree)
            for (int k = 0; k < 6; ++k)
              if (suffix == free_names[k]) joint = jt->second, local = k;
        }
      }
    }
    if (joint < 0 || joint_dof_count(joints_[joint].desc.type) == 0)
      return fail("animate: " + in_quotes(dof_name) + " is not a DOF of a joint defined above");

    SineTerm term;
    term.dof = local;  // local index, resolved to a global DOF index in finish()
    const bool angle = rotational_dof(joints_[joint].desc, local);
    bool have_amplitude = false, have_period = false;
    std::size_t i = 3;
    while (i < tok_.size()) {
      const std::string_view k = tok_[i++];
      if (i >= tok_.size()) return fail("expected a number after " + in_quotes(k));
      double* target = k == "amplitude" ? &term.amplitude
                       : k == "period"  ? &term.period
                       : k == "phase"   ? &term.phase
                       : k == "offset"  ? &term.offset
                                        : nullptr;
      if (!target)
        return fail("unexpected " + in_quotes(k) +
                    " in animate (expected amplitude, period, phase, offset)");
      const bool is_angle = k == "phase" || (angle && k != "period");
      if (!number_at(i++, *target, is_angle, is_angle ? "an angle" : "a number")) return false;
      if (k == "amplitude") have_amplitude = true;
      if (k == "period") {
        have_period = true;
        if (!(term.period > 0.0))
          return fail("period must be positive, got " + in_quotes(tok_[i - 1]));
      }
    }
    if (!have_amplitude || !have_period) return fail("animate needs 'amplitude A period P'");
    animation_.push_back({joint, line_, term});
    return true;
  }

  Result<Model> finish() {
    if (joints_.empty()) {
      line_ = std::max(line_, 1);
      fail("no joints (a model needs at least one 'joint NAME TYPE' block)");
      return make_error(error_);
    }
    std::vector<JointDesc> descs;
    descs.reserve(joints_.size());
    for (std::size_t i = 0; i < joints_.size(); ++i) {
      PendingJoint& j = joints_[i];
      if (i > 0 && j.desc.parent < 0) {
        fail_at(j.line, "joint " + in_quotes(j.desc.name) + " has no 'parent' line");
        return make_error(error_);
      }
      if (!j.center_given) {
        fail_at(j.line, "joint " + in_quotes(j.desc.name) + " has no 'center' line");
        return make_error(error_);
      }
      if ((j.desc.type == JointType::kRevolute || j.desc.type == JointType::kPrismatic) &&
          !j.axis_given) {
        fail_at(j.line, "joint " + in_quotes(j.desc.name) + " has no 'axis' line");
        return make_error(error_);
      }
      descs.push_back(j.desc);
    }
    int failed = -1;
    Result<Skeleton> skeleton = Skeleton::create(name_, std::move(descs), density_, &failed);
    if (!skeleton) {
      fail_at(failed >= 0 ? joints_[failed].line : 1, skeleton.error());
      return make_error(error_);
    }
    Model model(std::move(skeleton).value());
    model.damping = damping_;
    model.source = std::string(file_);
    for (const PendingAnimation& a : animation_) {
      SineTerm t = a.term;
      t.dof = model.skeleton.dof_offset(a.joint) + a.term.dof;
      model.animation.push_back(t);
    }
    return model;
  }

  struct PendingAnimation {
    int joint;
    int line;
    SineTerm term;
  };

  std::string_view text_;
  std::string_view file_;
  int line_ = 0;
  std::vector<std::string_view> tok_;
  std::string error_;
  std::string name_;
  double density_ = Skeleton::kDefaultDensity;
  double damping_ = Model::kDefaultDamping;
  std::vector<PendingJoint> joints_;
  std::map<std::string, int, std::less<>> index_;
  std::vector<PendingAnimation> animation_;
};

void put_vec3(std::ostringstream& out, const Vec3& v) {
  out << format_number(v.x) << ' ' << format_number(v.y) << ' ' << format_number(v.z);
}

}  // namespace

Result<Model> parse_model(std::string_view text, std::string_view file_name) {
  return Parser(text, file_name).run();
}

std::string format_model(const Model& model) {
  const Skeleton& s = model.skeleton;
  std::ostringstream out;
  out << "marionette-model " << kFormatVersion << "\n";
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

Result<Model> load_model_file(const std::filesystem::path& path) {
  Result<std::string> text = read_file(path);
  if (!text) return make_error(text.error());
  return parse_model(*text, path.string());
}

Result<void> save_model_file(const Model& model, const std::filesystem::path& path) {
  return write_file_atomic(path, format_model(model));
}

Result<Model> load_model(const std::filesystem::path& path) {
  const std::string ext = path.extension().string();
  if (ext == ".model" || ext.empty()) return load_model_file(path);
  if (ext == ".urdf") return load_urdf_file(path);
  // BVH: the skeleton, with the file's MOTION as Model::clip (default import options)
  if (ext == ".bvh" || ext == ".BVH") return load_bvh_file(path);
  return make_error(path.string() + ": unknown model file type " + in_quotes(ext) +
                    " (expected .model, .urdf or .bvh)");
}

}  // namespace marionette
