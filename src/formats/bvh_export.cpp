// BVH export: a skeleton and a clip as the standard BVH layout (see
// include/marionette/formats/bvh.hpp). Per joint and frame, with the joint's parent-from-body
// motion (R_local, p_local) from q:
//   position = units * M^T p_local      (ROOT and 6-channel JOINTs)
//   rotation = ZXY Euler angles of M^T R_local M, in degrees, continued from the previous frame
// where M maps file axes to ours, (x, y, z)_file -> (x, -z, y).
#include <algorithm>
#include <cmath>
#include <sstream>

#include "marionette/formats/bvh.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/formats/text.hpp"

namespace marionette {
namespace {

constexpr double kDegreesPerRadian = 180.0 / kPi;
// The sampling rate when the clip's keys are not evenly spaced (frames per second).
constexpr double kDefaultFps = 30.0;
// Keys count as evenly spaced when each is this close (relative to the clip's length) to its
// place on the grid.
constexpr double kEvenSpacingTolerance = 1e-9;
// Rotation channels of every joint: Zrotation Xrotation Yrotation, R = Rz Rx Ry.
constexpr std::array<int, 3> kEulerOrder = {2, 0, 1};
// Indentation stops growing at this depth (tabs), so the file stays linear in the joint count on
// a long chain (readers go by the braces, not the indentation).
constexpr int kMaxIndent = 32;
// The most motion values (frames x channels) a file is given, about 200 MB of text: a clip of
// 10 minutes at 30 fps on a 60-channel character is 1.1 million.
constexpr double kMaxMotionValues = 2e7;

Vec3 from_world(const Vec3& v) {
  return {v.x, v.z, -v.y};
}
// the number's text, with -0 written as 0
std::string number(double v) {
  return format_number(v + 0.0);
}
Mat3 rotation_to_file(const Mat3& r) {
  // M^T R M, with M's columns the images of the file axes
  const Mat3 m(Vec3(1, 0, 0), Vec3(0, 0, 1), Vec3(0, -1, 0));
  return glm::transpose(m) * r * m;
}

// How a joint is written.
enum class Kind {
  kRoot,      // ROOT, 6 channels
  kRotation,  // JOINT, 3 rotation channels
  kSixDof,    // JOINT, 6 channels
  kEndSite,   // End Site (a fixed leaf)
};

Kind kind_of(const Skeleton& s, int i) {
  if (i == 0) return Kind::kRoot;
  switch (s.joint_type(i)) {
    case JointType::kPrismatic:
    case JointType::kFree:
      return Kind::kSixDof;
    case JointType::kFixed:
      return s.children(i).empty() ? Kind::kEndSite : Kind::kRotation;
    case JointType::kRevolute:
    case JointType::kSpherical:
      break;
  }
  return Kind::kRotation;
}

// The bone tip of a leaf that is not an End Site: the far end of its link's geometry in the body
// frame, or a short stub along the bone that leads to it when it has none.
Vec3 leaf_tip(const Skeleton& s, int i) {
  Vec3 best(0.0);
  const auto consider = [&](const Vec3& p) {
    if (norm(p) > norm(best)) best = p;
  };
  for (const Shape& sh : s.link(i).shapes) {
    if (sh.type == ShapeType::kCapsule || sh.type == ShapeType::kCylinder) {
      consider(sh.from);
      consider(sh.to);
    } else {
      const double reach = std::max({sh.half_size.x, sh.half_size.y, sh.half_size.z});
      const double d = norm(sh.center);
      consider(d > 0.0 ? sh.center * ((d + reach) / d) : Vec3(0, 0, reach));
    }
  }
  constexpr double kMinTip = 1e-3;  // times the skeleton size
  constexpr double kStub = 0.05;    // times the skeleton size
  const double size = s.characteristic_length();
  if (norm(best) > kMinTip * size) return best;
  const Vec3 along = s.offset_in_parent(i);
  return norm(along) > 0.0 && i > 0 ? along * (kStub * size / norm(along))
                                    : Vec3(0, 0, kStub * size);
}

// A name BVH can hold: one word.
std::string bvh_name(const std::string& name) {
  std::string out = name;
  for (char& c : out)
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') c = '_';
  return out;
}

void put_vec3(std::ostringstream& out, const Vec3& v) {
  out << number(v.x) << ' ' << number(v.y) << ' ' << number(v.z);
}

// The joint's parent-from-body motion at q: rotation and the joint's position in the parent frame.
void local_motion(const Skeleton& s, int i, const std::vector<double>& q, Mat3& rotation,
                  Vec3& position) {
  const int k = s.dof_offset(i);
  rotation = Mat3(1.0);
  position = s.offset_in_parent(i);
  switch (s.joint_type(i)) {
    case JointType::kRevolute:
      rotation = rotation_about_axis(s.axis(i), q[k]);
      break;
    case JointType::kPrismatic:
      position += q[k] * s.axis(i);
      break;
    case JointType::kSpherical:
      rotation = exp_so3({q[k], q[k + 1], q[k + 2]});
      break;
    case JointType::kFree:
      position += Vec3(q[k], q[k + 1], q[k + 2]);
      rotation = exp_so3({q[k + 3], q[k + 4], q[k + 5]});
      break;
    case JointType::kFixed:
      break;
  }
}

class Writer {
 public:
  Writer(const Skeleton& s, double units) : s_(s), units_(units) {}

  // The HIERARCHY section, written without recursion (a chain may have 100000 joints): a stack
  // of joints to open, each followed by its closing brace once its children are written.
  std::string hierarchy() {
    out_ << "HIERARCHY\n";
    struct Item {
      int joint, depth;
      bool close;
    };
    std::vector<Item> stack = {{0, 0, false}};
    while (!stack.empty()) {
      const Item item = stack.back();
      stack.pop_back();
      const int i = item.joint;
      if (item.close) {
        if (s_.children(i).empty()) end_site(leaf_tip(s_, i), item.depth + 1);
        out_ << indent(item.depth) << "}\n";
        continue;
      }
      const Kind kind = kind_of(s_, i);
      if (kind == Kind::kEndSite) {
        end_site(s_.offset_in_parent(i), item.depth);
        continue;
      }
      const std::string pad = indent(item.depth);
      out_ << pad << (kind == Kind::kRoot ? "ROOT " : "JOINT ") << bvh_name(s_.joint_name(i))
           << "\n";
      out_ << pad << "{\n" << pad << "\tOFFSET ";
      put_vec3(out_, units_ * from_world(s_.offset_in_parent(i)));
      out_ << "\n" << pad << "\tCHANNELS ";
      if (kind == Kind::kRotation)
        out_ << "3 Zrotation Xrotation Yrotation\n";
      else
        out_ << "6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n";
      order_.push_back(i);
      // the closing brace after the children, which come off the stack in order
      stack.push_back({i, item.depth, true});
      const std::span<const int> children = s_.children(i);
      for (std::size_t c = children.size(); c-- > 0;)
        stack.push_back({children[c], item.depth + 1, false});
    }
    return out_.str();
  }
  // joints with channels, in file order
  const std::vector<int>& order() const { return order_; }

 private:
  static std::string indent(int depth) {
    return std::string(static_cast<std::size_t>(std::min(depth, kMaxIndent)), '\t');
  }

  void end_site(const Vec3& offset, int depth) {
    const std::string pad = indent(depth);
    out_ << pad << "End Site\n" << pad << "{\n" << pad << "\tOFFSET ";
    put_vec3(out_, units_ * from_world(offset));
    out_ << "\n" << pad << "}\n";
  }

  const Skeleton& s_;
  double units_;
  std::ostringstream out_;
  std::vector<int> order_;
};

bool evenly_spaced(const Clip& clip) {
  const std::size_t n = clip.keys.size();
  if (n < 2) return false;
  const double dt = clip.duration() / static_cast<double>(n - 1);
  const double tolerance = kEvenSpacingTolerance * std::max(1.0, clip.duration());
  for (std::size_t i = 0; i < n; ++i)
    if (std::abs(clip.keys[i].time - clip.start_time() - static_cast<double>(i) * dt) > tolerance)
      return false;
  return true;
}

}  // namespace

Result<std::string> format_bvh(const Skeleton& skeleton, const Clip& clip,
                               const BvhExportOptions& options) {
  if (!(options.units_per_metre > 0.0) || !std::isfinite(options.units_per_metre))
    return make_error("BVH export: units per metre must be a positive number");
  if (!(options.fps >= 0.0) || !std::isfinite(options.fps))
    return make_error("BVH export: frames per second must be a positive number");
  const Result<void> fits = check_clip(clip, skeleton);
  if (!fits) return make_error("the clip does not fit the model: " + fits.error());

  // the frames: the keys themselves when evenly spaced, else the clip sampled on a grid
  std::vector<std::vector<double>> frames;
  double frame_time;
  if (options.fps == 0.0 && evenly_spaced(clip)) {
    for (const ClipKey& k : clip.keys) frames.push_back(k.q);
    frame_time = clip.duration() / static_cast<double>(clip.keys.size() - 1);
  } else {
    // sampled as clamped: a looping clip would be back at its first key at its last key's time
    Clip clamped = clip;
    clamped.end = ClipEnd::kClamp;
    const double fps = options.fps > 0.0 ? options.fps : kDefaultFps;
    frame_time = 1.0 / fps;
    const double count = std::floor(clip.duration() * fps + 1e-9) + 1.0;
    double channels = 0.0;
    for (int i = 0; i < skeleton.joint_count(); ++i)
      channels += kind_of(skeleton, i) == Kind::kEndSite    ? 0.0
                  : kind_of(skeleton, i) == Kind::kRotation ? 3.0
                                                            : 6.0;
    if (count * channels > kMaxMotionValues)
      return make_error("BVH export: " + format_number(count) + " frames of " +
                        format_number(channels) + " channels is more than the " +
                        format_number(kMaxMotionValues) +
                        " motion values a file may hold (fewer frames per second?)");
    for (int f = 0; f < static_cast<int>(count); ++f) {
      std::vector<double> q;
      sample_clip(skeleton, clamped, clip.start_time() + f * frame_time, q);
      frames.push_back(std::move(q));
    }
  }

  Writer writer(skeleton, options.units_per_metre);
  std::ostringstream out;
  out << writer.hierarchy();
  out << "MOTION\nFrames: " << frames.size() << "\nFrame Time: " << format_number(frame_time)
      << "\n";
  // per channel joint, the previous frame's Euler angles, to continue from
  std::vector<Vec3> previous(writer.order().size(), Vec3(0.0));
  for (std::size_t f = 0; f < frames.size(); ++f) {
    bool first = true;
    const auto put = [&](double v) {
      out << (first ? "" : " ") << number(v);
      first = false;
    };
    for (std::size_t j = 0; j < writer.order().size(); ++j) {
      const int i = writer.order()[j];
      Mat3 rotation;
      Vec3 position;
      local_motion(skeleton, i, frames[f], rotation, position);
      if (kind_of(skeleton, i) != Kind::kRotation) {
        const Vec3 p = options.units_per_metre * from_world(position);
        put(p.x), put(p.y), put(p.z);
      }
      Vec3 angles = euler_from_rotation(rotation_to_file(rotation), kEulerOrder);
      for (int a = 0; a < 3; ++a) {
        if (f > 0) angles[a] += 2.0 * kPi * std::round((previous[j][a] - angles[a]) / (2.0 * kPi));
        put(angles[a] * kDegreesPerRadian);
      }
      previous[j] = angles;
    }
    out << "\n";
  }
  return out.str();
}

Result<void> save_bvh_file(const Skeleton& skeleton, const Clip& clip,
                           const std::filesystem::path& path, const BvhExportOptions& options) {
  Result<std::string> text = format_bvh(skeleton, clip, options);
  if (!text) return make_error(path.string() + ": " + text.error());
  return write_file_atomic(path, *text);
}

}  // namespace marionette
