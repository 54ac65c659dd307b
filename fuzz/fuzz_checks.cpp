// The contract checks behind every fuzz target (see fuzz_checks.hpp).
#include "fuzz_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "marionette/commandline/cli_values.hpp"
#include "marionette/commandline/options.hpp"
#include "marionette_all.hpp"  // every public header (generated): targets.def may name any parser

namespace marionette::fuzz {
namespace {

// Times (seconds) at which a model's motion is sampled and posed.
constexpr double kSampleTimes[] = {0.0, 0.37, 1.0, 12.5};

bool finite(const Vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}
bool finite(const Mat3& m) {
  return finite(m[0]) && finite(m[1]) && finite(m[2]);
}
bool finite(const Rigid& r) {
  return finite(r.rotation) && finite(r.translation);
}
bool finite(const std::vector<double>& q) {
  return std::all_of(q.begin(), q.end(), [](double v) { return std::isfinite(v); });
}

// "" if forward kinematics of `q` and the centre of mass are finite, else what is not.
std::string check_pose(const Skeleton& s, const std::vector<double>& q, const std::string& what) {
  if (!finite(q)) return what + ": q is not finite";
  Pose pose(s);
  pose.q = q;
  forward_kinematics(s, pose);
  for (int i = 0; i < s.joint_count(); ++i)
    if (!finite(pose.world_from_body[i]))
      return what + ": forward kinematics of link " + std::to_string(i) + " is not finite";
  for (const Vec3& axis : pose.dof_axis_world)
    if (!finite(axis)) return what + ": a world DOF axis is not finite";
  if (!finite(center_of_mass(s, pose))) return what + ": the centre of mass is not finite";
  return {};
}

// "" if a loaded skeleton keeps Skeleton's promises (skeleton.hpp), else the first broken one.
std::string check_skeleton(const Skeleton& s) {
  if (s.joint_count() < 1) return "a skeleton without joints";
  for (int i = 0; i < s.joint_count(); ++i) {
    const std::string joint = "joint " + std::to_string(i);
    if ((i == 0) != (s.parent(i) < 0) || s.parent(i) >= i) return joint + ": bad parent order";
    if (!finite(s.center(i)) || !finite(s.axis(i)) || !finite(s.offset_in_parent(i)))
      return joint + ": centre, axis or offset not finite";
    const Link& link = s.link(i);
    if (link.name.empty() || s.joint_name(i).empty()) return joint + ": an empty name";
    if (!std::isfinite(link.mass) || link.mass < 0.0) return joint + ": mass not finite";
    if (!finite(link.com_body)) return joint + ": centre of mass not finite";
    for (const Shape& shape : link.shapes)
      if (!finite(shape.body_from_shape) || !finite(shape.half_size) ||
          !(shape.half_size.x > 0.0) || !std::isfinite(shape.volume()))
        return joint + ": a shape with numbers that are not finite or not positive";
  }
  for (int k = 0; k < s.dof_count(); ++k)
    if (std::isnan(s.lower(k)) || std::isnan(s.upper(k)) || s.lower(k) > s.upper(k) ||
        !std::isfinite(s.weight(k)) || !(s.weight(k) > 0.0))
      return "DOF " + std::to_string(k) + ": limits or weight out of order";
  if (!std::isfinite(s.total_mass())) return "the total mass is not finite";
  if (!std::isfinite(s.characteristic_length()) || !(s.characteristic_length() > 0.0))
    return "the characteristic length is not finite";
  return {};
}

// "" if a loaded model is usable: its skeleton, animation, clip, and poses along its motion.
std::string check_model(const Model& model) {
  const Skeleton& s = model.skeleton;
  if (std::string p = check_skeleton(s); !p.empty()) return p;
  if (!std::isfinite(model.damping) || !(model.damping > 0.0)) return "damping not positive";
  for (const SineTerm& t : model.animation)
    if (t.dof < 0 || t.dof >= s.dof_count() || !std::isfinite(t.offset) ||
        !std::isfinite(t.amplitude) || !std::isfinite(t.phase) || !std::isfinite(t.period) ||
        !(t.period > 0.0))
      return "an animation term out of range";
  if (model.clip) {
    const Result<void> fits = check_clip(*model.clip, s);
    if (!fits) return "the model's clip does not fit it: " + fits.error();
  }
  if (std::string p = check_pose(s, Pose(s).q, "the rest pose"); !p.empty()) return p;
  std::vector<double> q;
  for (const double t : kSampleTimes) {
    sample_model_motion(model, t, q);
    if (std::string p = check_pose(s, q, "the motion at " + format_number(t) + " s"); !p.empty())
      return p;
  }
  return {};
}

// "" if format_model's text of `model` parses back to the same text.
std::string check_model_round_trip(const Model& model) {
  const std::string text = format_model(model);
  const Result<Model> again = parse_model(text, "written.model");
  if (!again) return "format_model wrote text that does not parse: " + again.error();
  if (again->skeleton.joint_count() != model.skeleton.joint_count() ||
      again->skeleton.dof_count() != model.skeleton.dof_count())
    return "format_model's text parses to a different skeleton";
  if (format_model(*again) != text) return "format_model's text changes when read back";
  return {};
}

// "" if format_bvh of the skeleton (with `clip`, or its rest pose) parses as BVH again.
std::string check_bvh_export(const Model& model) {
  Clip clip;
  if (model.clip) {
    clip = *model.clip;
  } else {
    clip = make_clip(model.skeleton);
    set_key(clip, 0.0, Pose(model.skeleton).q);
  }
  const Result<std::string> text = format_bvh(model.skeleton, clip);
  if (!text) return {};  // a clean refusal is fine
  const Result<Model> again = parse_bvh(*text, "export.bvh");
  if (!again) return "format_bvh wrote text that does not parse: " + again.error();
  return check_model(*again);
}

// What a parsed clip promises on its own: names, sizes, increasing finite times, finite values.
std::string check_clip_alone(const Clip& clip) {
  for (const std::string& name : clip.dof_names)
    if (name.empty() || !is_valid_utf8(name)) return "an empty or non-UTF-8 DOF name";
  for (std::size_t i = 0; i < clip.keys.size(); ++i) {
    const ClipKey& k = clip.keys[i];
    if (k.q.size() != clip.dof_names.size() || !std::isfinite(k.time) || !finite(k.q) ||
        (i > 0 && !(k.time > clip.keys[i - 1].time)))
      return "key " + std::to_string(i) + " out of order, of the wrong size or not finite";
  }
  return {};
}

// Two doubles with the same bits (a round trip must not lose any).
bool same_bits(double a, double b) {
  std::uint64_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

std::string check_clip_round_trip(const Clip& clip) {
  const Result<Clip> again = parse_clip(format_clip(clip), "written.clip");
  if (!again) return "format_clip wrote text that does not parse: " + again.error();
  if (again->model != clip.model || again->end != clip.end || again->dof_names != clip.dof_names ||
      again->keys.size() != clip.keys.size())
    return "format_clip's text parses to a different clip header";
  for (std::size_t i = 0; i < clip.keys.size(); ++i) {
    const ClipKey &a = clip.keys[i], &b = again->keys[i];
    bool same = same_bits(a.time, b.time) && a.q.size() == b.q.size();
    for (std::size_t k = 0; same && k < a.q.size(); ++k) same = same_bits(a.q[k], b.q[k]);
    if (!same) return "format_clip's text parses to different numbers in key " + std::to_string(i);
  }
  return {};
}

// The skeleton clips are fitted to: every joint type, limited and unlimited hinges.
const Skeleton& clip_skeleton() {
  static const Skeleton skeleton = [] {
    Result<Model> m = parse_model(
        "name Every joint\n"
        "joint root free\n  center 0 0 1\n  sphere center 0 0 0 radius 0.1\n"
        "joint hip spherical\n  parent root\n  center 0 0 0.9\n"
        "  capsule from 0 0 0 to 0 0 -0.4 radius 0.05\n"
        "joint knee revolute\n  parent hip\n  center 0 0 0.5\n  axis 1 0 0\n  limit 0 150deg\n"
        "  capsule from 0 0 0 to 0 0 -0.4 radius 0.04\n"
        "joint wheel revolute\n  parent root\n  center 0.2 0 1\n  axis 0 1 0\n"
        "  cylinder from 0 -0.05 0 to 0 0.05 0 radius 0.1\n"
        "joint slide prismatic\n  parent root\n  center -0.2 0 1\n  axis 0 0 1\n  limit -1 1\n"
        "  box center 0 0 0 size 0.1 0.1 0.1\n",
        "every_joint.model");
    if (!m) std::abort();  // the fixture itself is broken
    return m->skeleton;
  }();
  return skeleton;
}

// A small arm the --pin parser looks links up in.
const Model& pin_model() {
  static const Model model = [] {
    Result<Model> m = parse_model(
        "joint shoulder revolute\n  center 0 0 1\n  axis 0 1 0\n  link upper_arm\n"
        "joint elbow revolute\n  parent shoulder\n  center 0.5 0 1\n  axis 0 1 0\n  link forearm\n",
        "arm.model");
    if (!m) std::abort();
    return std::move(m).value();
  }();
  return model;
}

// "" if `error` is one line starting with `prefix`.
std::string check_one_line(const std::string& error, std::string_view prefix) {
  if (error.empty()) return "an empty error message";
  if (error.find_first_of("\n\r") != std::string::npos)
    return "the error is not one line: " + error;
  if (error.compare(0, prefix.size(), prefix) != 0)
    return "the error does not start with '" + std::string(prefix) + "': " + error;
  return {};
}

}  // namespace

std::string check_error(const std::string& error, std::string_view input) {
  const std::string prefix = std::string(kInputName) + ":";
  if (std::string p = check_one_line(error, prefix); !p.empty()) return p;
  // LINE: a positive number, at most the input's line count, then ": " and the message
  std::size_t i = prefix.size();
  long line = 0;
  while (i < error.size() && error[i] >= '0' && error[i] <= '9' && line < 1000000000)
    line = 10 * line + (error[i++] - '0');
  const long lines = 1 + std::count(input.begin(), input.end(), '\n');
  if (i == prefix.size() || line < 1 || line > lines)
    return "the error names no line of the input (it has " + std::to_string(lines) + "): " + error;
  if (error.compare(i, 2, ": ") != 0 || error.size() <= i + 2)
    return "expected ': ' and a message after the line number: " + error;
  return {};
}

std::string feed_model_file(std::string_view input) {
  const Result<Model> model = parse_model(input, kInputName);
  if (!model) return check_error(model.error(), input);
  if (std::string p = check_model(*model); !p.empty()) return p;
  if (std::string p = check_model_round_trip(*model); !p.empty()) return p;
  return check_bvh_export(*model);
}

std::string feed_urdf(std::string_view input) {
  const Result<Model> model = parse_urdf(input, kInputName);
  if (!model) return check_error(model.error(), input);
  if (std::string p = check_model(*model); !p.empty()) return p;
  return check_model_round_trip(*model);
}

std::string feed_bvh(std::string_view input) {
  const Result<Model> model = parse_bvh(input, kInputName);
  if (!model) return check_error(model.error(), input);
  if (!model->clip) return "a BVH model without its clip";
  if (std::string p = check_model(*model); !p.empty()) return p;
  if (std::string p = check_model_round_trip(*model); !p.empty()) return p;
  return check_bvh_export(*model);
}

std::string feed_clip_file(std::string_view input) {
  const Result<Clip> alone = parse_clip(input, kInputName);
  if (!alone) {
    if (std::string p = check_error(alone.error(), input); !p.empty()) return p;
  } else {
    if (std::string p = check_clip_alone(*alone); !p.empty()) return p;
    if (std::string p = check_clip_round_trip(*alone); !p.empty()) return p;
  }
  // fitted to a skeleton: its own error contract, then playback along the keys
  const Skeleton& s = clip_skeleton();
  const Result<Clip> fitted = parse_clip(input, kInputName, &s);
  if (!fitted) return check_error(fitted.error(), input);
  if (!alone) return "the clip loads for a skeleton but not on its own: " + alone.error();
  const Result<void> fits = check_clip(*fitted, s);
  if (!fits) return "a clip loaded for a skeleton does not fit it: " + fits.error();
  std::vector<double> times = {fitted->start_time() - 1.0, fitted->end_time() + 1.0};
  for (std::size_t i = 0; i < fitted->keys.size() && i < 64; ++i) {
    times.push_back(fitted->keys[i].time);
    if (i + 1 < fitted->keys.size())
      times.push_back(0.5 * (fitted->keys[i].time + fitted->keys[i + 1].time));
  }
  std::vector<double> q;
  for (const double t : times) {
    sample_clip(s, *fitted, t, q);
    if (std::string p = check_pose(s, q, "the clip at " + format_number(t) + " s"); !p.empty())
      return p;
  }
  return {};
}

std::string feed_cli_values(std::string_view input) {
  if (input.empty()) return {};
  const unsigned char which = static_cast<unsigned char>(input[0]);
  const std::string_view text = input.substr(1);
  switch (which % 8) {
    case 0: {  // a number reads back from its own text, bit for bit
      const std::optional<double> v = parse_number(text);
      if (!v) return {};
      if (!std::isfinite(*v)) return "parse_number returned a non-finite number";
      const std::optional<double> again = parse_number(format_number(*v));
      if (!again || !same_bits(*again, *v)) return "format_number does not read back";
      return {};
    }
    case 1: {
      const std::optional<double> v = parse_angle(text);
      return !v || std::isfinite(*v) ? std::string() : "parse_angle returned a non-finite angle";
    }
    case 2: {
      const std::optional<int> v = parse_count(text);
      return !v || *v >= 0 ? std::string() : "parse_count returned a negative count";
    }
    case 3:
    case 4: {  // one number per separator-delimited part
      const auto list = parse_number_list(text, ',', which % 8 == 4);
      if (!list) return {};
      const std::size_t parts =
          text.empty() ? 0
                       : 1 + static_cast<std::size_t>(std::count(text.begin(), text.end(), ','));
      if (list->size() != parts) return "parse_number_list returned the wrong count";
      return finite(*list) ? std::string() : "parse_number_list returned a non-finite number";
    }
    case 5: {  // --q with a count from the second byte
      if (text.empty()) return {};
      const std::size_t count = static_cast<unsigned char>(text[0]) % 16;
      const Result<std::vector<double>> list =
          cli::parse_exact_list(text.substr(1), count, "--q", "the model's DOF count");
      if (!list) return check_one_line(list.error(), "--q: ");
      return list->size() == count && finite(*list) ? std::string()
                                                    : "parse_exact_list returned a wrong list";
    }
    case 6: {  // --pin LINK:lx,ly,lz=wx,wy,wz
      const Skeleton& s = pin_model().skeleton;
      const Result<Pin> pin = cli::parse_pin(text, pin_model());
      if (!pin) return check_one_line(pin.error(), "--pin: ");
      if (pin->link < 0 || pin->link >= s.link_count() || !finite(pin->p_body) ||
          !finite(pin->target))
        return "parse_pin returned a bad pin";
      return {};
    }
    default: {  // an argument list, split at NUL bytes, against the options of a command
      std::vector<std::string> args;
      std::size_t start = 0;
      for (std::size_t i = 0; i <= text.size(); ++i)
        if (i == text.size() || text[i] == '\0') {
          args.emplace_back(text.substr(start, i - start));
          start = i + 1;
        }
      const std::vector<cli::OptionSpec> specs = {
          {"model", "FILE", "model", false, true},
          {"q", "LIST", "joint values"},
          {"pin", "PIN", "a pin", true},
          {"json", "", "JSON output"},
      };
      const Result<cli::ParsedArgs> parsed = cli::parse_args(args, specs, "fk");
      if (!parsed) return check_one_line(parsed.error(), "marionette fk: ");
      if (!parsed->has("model")) return "parse_args accepted a list without the required option";
      return {};
    }
  }
}

namespace {

const Target kTargets[] = {
#define MARIONETTE_FUZZ_TARGET(name, extensions, feed) {#name, extensions, feed},
#include "targets.def"
#undef MARIONETTE_FUZZ_TARGET
};

}  // namespace

std::span<const Target> targets() {
  return kTargets;
}

const Target* find_target(std::string_view name) {
  for (const Target& t : kTargets)
    if (name == t.name) return &t;
  return nullptr;
}

}  // namespace marionette::fuzz
