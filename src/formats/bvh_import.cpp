// BVH import: HIERARCHY -> Skeleton, MOTION -> Clip. The mapping is stated in
// include/marionette/formats/bvh.hpp:
//   c_i = scale * M (sum of OFFSETs from the root to i),       M: (x, y, z)_file -> (x, -z, y)
//   R_local = R_c1(v1) R_c2(v2) R_c3(v3) about the axes M e_c,  r = log R_local (continuous)
//   t = scale * M (position channels - OFFSET)                   (free joints)
// The parser reads the file line by line, so every error names the line it is about.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>

#include "marionette/formats/bone_geometry.hpp"
#include "marionette/formats/bvh.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/formats/text.hpp"

namespace marionette {
namespace {

// A file with more joints than this is rejected rather than built (as in model files).
constexpr int kMaxJoints = 100000;
// A MOTION section may have up to this many frame lines more or fewer than 'Frames:' declares
// (extra lines are checked, then ignored; missing frames are dropped), as Blender reads such
// files; a larger mismatch is an error.
constexpr int kFrameCountSlack = 5;
constexpr double kRadiansPerDegree = kPi / 180.0;
// Rest heights (file units) up to which a file is taken as metres, then as centimetres.
constexpr double kMetresUpTo = 3.0;
constexpr double kCentimetresUpTo = 300.0;

// channel kinds, in the order of Blender's lookup table
enum Channel { kXposition, kYposition, kZposition, kXrotation, kYrotation, kZrotation };
const char* const kChannelNames[] = {"Xposition", "Yposition", "Zposition",
                                     "Xrotation", "Yrotation", "Zrotation"};
bool is_rotation(int channel) {
  return channel >= kXrotation;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) !=
        std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

// Whitespace-separated words (BVH has no comments, so '#' is an ordinary character here).
std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    const std::size_t start = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > start) words.push_back(line.substr(start, i - start));
  }
  return words;
}

std::string in_quotes(std::string_view s) {
  return quoted(s);
}

// The note on a number that parses but is out of the files' range (text.hpp).
std::string out_of_range(const std::optional<double>& v) {
  return v ? " (numbers in BVH files are " + std::string(kFileNumberRange) + ")" : "";
}

// One ROOT, JOINT or End Site of the hierarchy.
struct Node {
  std::string name;  // End Sites get theirs when the skeleton is built
  int parent = -1;
  int line = 0;
  bool end_site = false;
  bool offset_given = false;
  bool channels_given = false;
  Vec3 offset{0.0};           // file units, in the parent's frame
  std::vector<int> channels;  // Channel values, in file order
  int first_value = 0;        // index of its first channel in a frame line
};

class BvhParser {
 public:
  BvhParser(std::string_view text, std::string_view file, const BvhImportOptions& options)
      : text_(skip_byte_order_mark(text)), file_(file), options_(options) {}

  Result<Model> run() {
    if (!(options_.scale >= 0.0) || !std::isfinite(options_.scale))
      return make_error(std::string(file_) + ": the BVH scale must be a positive number of " +
                        "metres per file unit (or 0 to detect it)");
    std::size_t pos = 0;
    while (pos <= text_.size()) {
      const std::size_t end = text_.find('\n', pos);
      const std::string_view line =
          text_.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
      ++line_;
      tok_ = split_words(line);
      if (!tok_.empty()) {
        last_line_ = line_;
        if (!(state_ == State::kFrames ? frame_line() : header_line())) return make_error(error_);
      }
      if (end == std::string_view::npos) break;
      pos = end + 1;
    }
    line_ = std::max(last_line_, 1);
    if (!finish()) return make_error(error_);
    model_->clip = std::move(clip_);
    return std::move(*model_);
  }

 private:
  enum class State { kStart, kHierarchy, kFrameCount, kFrameTime, kFrames };

  bool fail(const std::string& what) {
    error_ = std::string(file_) + ":" + std::to_string(line_) + ": " + what;
    return false;
  }

  std::string describe(int node) const {
    const Node& n = nodes_[static_cast<std::size_t>(node)];
    if (n.end_site)
      return "the End Site of '" + nodes_[static_cast<std::size_t>(n.parent)].name + "'";
    return (n.parent < 0 ? "ROOT '" : "joint '") + n.name + "'";
  }
  std::string line_text() const {
    std::string s;
    for (std::string_view t : tok_) s += (s.empty() ? "" : " ") + std::string(t);
    return in_quotes(s.size() > 40 ? s.substr(0, 40) + "..." : s);
  }

  // HIERARCHY, the joint blocks, MOTION and its two header lines
  bool header_line() {
    const std::string_view key = tok_[0];
    switch (state_) {
      case State::kStart:
        if (tok_.size() != 1 || !iequals(key, "HIERARCHY"))
          return fail("expected 'HIERARCHY' as the first line, got " + line_text());
        state_ = State::kHierarchy;
        return true;
      case State::kFrameCount: {
        const auto n =
            tok_.size() == 2 && iequals(key, "Frames:") ? parse_count(tok_[1]) : std::nullopt;
        if (!n) return fail("expected 'Frames: N' after 'MOTION', got " + line_text());
        frames_ = *n;
        frames_line_ = line_;
        state_ = State::kFrameTime;
        return true;
      }
      case State::kFrameTime: {
        const auto t = tok_.size() == 3 && iequals(key, "Frame") && iequals(tok_[1], "Time:")
                           ? parse_number(tok_[2])
                           : std::nullopt;
        if (!t || *t < 0.0 || !within_file_range(*t))
          return fail("expected 'Frame Time: SECONDS' after 'Frames:', got " + line_text() +
                      (t && *t >= 0.0 ? out_of_range(t) : ""));
        if (*t == 0.0 && frames_ > 1)
          return fail("'Frame Time' must be positive for a motion of " + std::to_string(frames_) +
                      " frames");
        frame_time_ = *t;
        state_ = State::kFrames;
        return build_skeleton();
      }
      case State::kHierarchy:
      case State::kFrames:
        break;
    }
    if (pending_ >= 0) {
      if (tok_.size() == 1 && key == "{") {
        open_.push_back(pending_);
        pending_ = -1;
        return true;
      }
      return fail("expected '{' after the line of " + describe(pending_) + ", got " + line_text());
    }
    if (iequals(key, "ROOT") || iequals(key, "JOINT")) return joint_line(iequals(key, "ROOT"));
    if (iequals(key, "End")) return end_site_line();
    if (key == "{") return fail("unexpected '{' (it opens the ROOT, JOINT or End Site above it)");
    if (key == "}") return close_line();
    if (iequals(key, "OFFSET")) return offset_line();
    if (iequals(key, "CHANNELS")) return channels_line();
    if (iequals(key, "MOTION")) {
      if (!open_.empty())
        return fail("expected '}' to close " + describe(open_.back()) + " (opened at line " +
                    std::to_string(nodes_[static_cast<std::size_t>(open_.back())].line) +
                    ") before 'MOTION'");
      if (nodes_.empty()) return fail("expected a ROOT before 'MOTION'");
      if (tok_.size() != 1) return fail("expected 'MOTION' alone on its line, got " + line_text());
      state_ = State::kFrameCount;
      return true;
    }
    if (root_done_) return fail("expected 'MOTION' after the hierarchy, got " + line_text());
    return fail("unknown keyword " + in_quotes(key) +
                " (expected ROOT, JOINT, End Site, OFFSET, CHANNELS, '{', '}' or MOTION)");
  }

  // a trailing '{' on a ROOT / JOINT / End Site line opens its block at once
  bool trailing_brace() {
    if (tok_.size() > 1 && tok_.back() == "{") {
      tok_.pop_back();
      return true;
    }
    return false;
  }

  bool add_node(Node node, bool brace) {
    if (static_cast<int>(nodes_.size()) >= kMaxJoints)
      return fail("more than " + std::to_string(kMaxJoints) + " joints");
    nodes_.push_back(std::move(node));
    const int index = static_cast<int>(nodes_.size()) - 1;
    if (brace)
      open_.push_back(index);
    else
      pending_ = index;
    return true;
  }

  bool joint_line(bool root) {
    const bool brace = trailing_brace();
    if (root && root_done_) return fail("a second ROOT: only one skeleton per file is supported");
    if (root && !open_.empty())
      return fail("'ROOT' inside " + describe(open_.back()) + " (expected 'JOINT')");
    if (!root && open_.empty())
      return fail(root_done_ ? "'JOINT' after the ROOT's closing '}'" : "'JOINT' before 'ROOT'");
    if (!root && nodes_[static_cast<std::size_t>(open_.back())].end_site)
      return fail("an End Site cannot contain joints");
    if (tok_.size() < 2) return fail("expected a joint name after " + in_quotes(tok_[0]));
    // a name with spaces is joined with '_', as Blender does; '#' would start a comment in our
    // own files
    Node node;
    for (std::size_t i = 1; i < tok_.size(); ++i)
      node.name += (i > 1 ? "_" : "") + std::string(tok_[i]);
    std::replace(node.name.begin(), node.name.end(), '#', '_');
    if (!is_valid_utf8(node.name)) return fail("joint name is not valid UTF-8");
    const auto [it, fresh] = names_.emplace(node.name, line_);
    if (!fresh)
      return fail("joint name " + in_quotes(node.name) + " already used at line " +
                  std::to_string(it->second));
    node.parent = open_.empty() ? -1 : open_.back();
    node.line = line_;
    return add_node(std::move(node), brace);
  }

  bool end_site_line() {
    const bool brace = trailing_brace();
    if (tok_.size() < 2 || !iequals(tok_[1], "Site"))
      return fail("expected 'End Site', got " + line_text());
    if (open_.empty()) return fail("'End Site' outside a joint");
    if (nodes_[static_cast<std::size_t>(open_.back())].end_site)
      return fail("an End Site cannot contain an End Site");
    Node node;
    node.end_site = true;
    node.parent = open_.back();
    node.line = line_;
    return add_node(std::move(node), brace);
  }

  bool close_line() {
    if (tok_.size() != 1) return fail("expected '}' alone on its line, got " + line_text());
    if (open_.empty()) return fail("unexpected '}' (no joint is open)");
    const int node = open_.back();
    if (!nodes_[static_cast<std::size_t>(node)].offset_given)
      return fail(describe(node) + " (line " +
                  std::to_string(nodes_[static_cast<std::size_t>(node)].line) + ") has no OFFSET");
    open_.pop_back();
    if (open_.empty()) root_done_ = true;
    return true;
  }

  Node* open_node(std::string_view key) {
    if (open_.empty()) {
      fail(in_quotes(key) + " outside a joint");
      return nullptr;
    }
    return &nodes_[static_cast<std::size_t>(open_.back())];
  }

  bool offset_line() {
    Node* node = open_node("OFFSET");
    if (!node) return false;
    if (node->offset_given) return fail("a second OFFSET for " + describe(open_.back()));
    if (tok_.size() != 4)
      return fail("expected 3 numbers after 'OFFSET', got " + std::to_string(tok_.size() - 1) +
                  " value" + (tok_.size() == 2 ? "" : "s"));
    for (int k = 0; k < 3; ++k) {
      const auto v = parse_number(tok_[static_cast<std::size_t>(k) + 1]);
      if (!v || !within_file_range(*v))
        return fail("expected 3 numbers after 'OFFSET', got " +
                    in_quotes(tok_[static_cast<std::size_t>(k) + 1]) + out_of_range(v));
      node->offset[k] = *v;
    }
    node->offset_given = true;
    return true;
  }

  bool channels_line() {
    Node* node = open_node("CHANNELS");
    if (!node) return false;
    if (node->end_site) return fail("an End Site has no CHANNELS");
    if (node->channels_given) return fail("a second CHANNELS for " + describe(open_.back()));
    const auto count = tok_.size() >= 2 ? parse_count(tok_[1]) : std::nullopt;
    if (!count)
      return fail("expected a channel count after 'CHANNELS', got " +
                  in_quotes(tok_.size() >= 2 ? tok_[1] : ""));
    if (*count > 6)
      return fail("'CHANNELS " + std::to_string(*count) +
                  "': a joint has at most 6 channels (3 positions, 3 rotations)");
    const std::size_t listed = tok_.size() - 2;
    if (listed != static_cast<std::size_t>(*count))
      return fail("'CHANNELS " + std::to_string(*count) + "' lists " + std::to_string(listed) +
                  " channel name" + (listed == 1 ? "" : "s") + " (bad channel count)");
    for (std::size_t i = 2; i < tok_.size(); ++i) {
      int channel = -1;
      for (int c = 0; c < 6; ++c)
        if (iequals(tok_[i], kChannelNames[c])) channel = c;
      if (channel < 0)
        return fail("unknown channel " + in_quotes(tok_[i]) +
                    " (expected Xposition, Yposition, Zposition, Xrotation, Yrotation or "
                    "Zrotation)");
      if (std::find(node->channels.begin(), node->channels.end(), channel) != node->channels.end())
        return fail("channel " + in_quotes(tok_[i]) + " appears twice");
      node->channels.push_back(channel);
    }
    node->channels_given = true;
    node->first_value = value_count_;
    value_count_ += *count;
    return true;
  }

  Vec3 to_world(const Vec3& v) const { return options_.z_up ? v : Vec3(v.x, -v.z, v.y); }
  Vec3 file_axis(int channel) const {
    Vec3 e(0.0);
    e[channel % 3] = 1.0;
    return to_world(e);
  }

  // the skeleton, once the hierarchy and the MOTION header are read
  bool build_skeleton() {
    const std::size_t n = nodes_.size();
    // rest positions in file units, and the rest height along the file's up axis
    std::vector<Vec3> rest(n);
    const int up = options_.z_up ? 2 : 1;
    double lo = 0.0, hi = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const int p = nodes_[i].parent;
      rest[i] = (p < 0 ? Vec3(0.0) : rest[static_cast<std::size_t>(p)]) + nodes_[i].offset;
      lo = i == 0 ? rest[i][up] : std::min(lo, rest[i][up]);
      hi = i == 0 ? rest[i][up] : std::max(hi, rest[i][up]);
    }
    const double height = hi - lo;
    scale_ = options_.scale > 0.0 ? options_.scale : detect_bvh_scale(height);

    std::vector<JointDesc> joints(n);
    for (std::size_t i = 0; i < n; ++i) {
      Node& node = nodes_[i];
      JointDesc& d = joints[i];
      if (node.end_site) {
        // PARENT_end, made unique against every joint name
        const std::string base = nodes_[static_cast<std::size_t>(node.parent)].name + "_end";
        node.name = base;
        for (int k = 2; names_.count(node.name) != 0; ++k) node.name = base + std::to_string(k);
        names_.emplace(node.name, node.line);
      }
      d.name = node.name;
      d.link.name = node.name;
      d.parent = node.parent;
      d.center = scale_ * to_world(rest[i]);
      int positions = 0, rotations = 0, axis_channel = -1;
      for (int c : node.channels) {
        if (is_rotation(c)) {
          ++rotations;
          axis_channel = c;
        } else {
          ++positions;
        }
      }
      if (positions > 0) {
        d.type = JointType::kFree;
      } else if (rotations >= 2) {
        d.type = JointType::kSpherical;
      } else if (rotations == 1) {
        d.type = JointType::kRevolute;
        d.axis = file_axis(axis_channel);
      } else {
        d.type = JointType::kFixed;
      }
    }
    // BVH has no geometry: a capsule along each bone (bone_geometry.hpp)
    add_bone_geometry(joints);

    const std::filesystem::path path(file_);
    Result<Skeleton> skeleton = Skeleton::create(path.stem().string(), std::move(joints));
    if (!skeleton) return fail(skeleton.error());
    model_.emplace(std::move(skeleton).value());
    model_->source = std::string(file_);
    clip_ = make_clip(model_->skeleton);
    clip_.end = ClipEnd::kLoop;
    clip_.keys.reserve(std::min<std::size_t>(static_cast<std::size_t>(frames_), 1u << 16));

    char note[256];
    std::snprintf(note, sizeof note,
                  "BVH: %d joints (%d DOF), %d frames; 1 file unit = %g m (%s; rest height %g "
                  "units), %s",
                  model_->skeleton.joint_count(), model_->skeleton.dof_count(), frames_, scale_,
                  options_.scale > 0.0 ? "as given" : "detected", height,
                  options_.z_up ? "z-up as in the file" : "y-up turned to z-up");
    model_->notes.emplace_back(note);
    return true;
  }

  // one line of MOTION data: a frame, one value per channel
  bool frame_line() {
    const bool extra = frame_index_ >= frames_;
    if (frame_index_ >= frames_ + kFrameCountSlack)
      return fail("more frame lines than 'Frames: " + std::to_string(frames_) + "' (line " +
                  std::to_string(frames_line_) + ") declares, by more than " +
                  std::to_string(kFrameCountSlack) + " (frame count mismatch)");
    const std::string frame = "frame " + std::to_string(frame_index_ + 1);
    if (tok_.size() != static_cast<std::size_t>(value_count_))
      return fail(frame + " has " + std::to_string(tok_.size()) + " values, expected " +
                  std::to_string(value_count_) + " (one per channel in HIERARCHY)");
    values_.resize(tok_.size());
    for (std::size_t i = 0; i < tok_.size(); ++i) {
      const auto v = parse_number(tok_[i]);
      if (!v || !within_file_range(*v))
        return fail(frame + ", " + describe_value(static_cast<int>(i)) +
                    ": expected a number, got " + in_quotes(tok_[i]) + out_of_range(v));
      values_[i] = *v;
    }
    // a line past the declared count is checked like a frame, then left out
    if (!extra) add_key();
    ++frame_index_;
    return true;
  }

  std::string describe_value(int value) const {
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const Node& n = nodes_[i];
      const int k = value - n.first_value;
      if (k >= 0 && k < static_cast<int>(n.channels.size()))
        return "value " + std::to_string(value + 1) + " (" + kChannelNames[n.channels[k]] +
               " of '" + n.name + "')";
    }
    return "value " + std::to_string(value + 1);
  }

  // values_ -> q, each rotation vector next to the previous frame's
  void add_key() {
    const Skeleton& s = model_->skeleton;
    ClipKey key;
    key.time = frame_index_ * frame_time_;
    key.q.assign(static_cast<std::size_t>(s.dof_count()), 0.0);
    const std::vector<double>* previous = clip_.keys.empty() ? nullptr : &clip_.keys.back().q;
    for (std::size_t i = 0; i < nodes_.size(); ++i) {
      const Node& node = nodes_[i];
      const int joint = static_cast<int>(i);
      const int k = s.dof_offset(joint);
      const JointType type = s.joint_type(joint);
      if (type == JointType::kFixed) continue;
      Vec3 position = node.offset;
      Mat3 rotation(1.0);
      double angle = 0.0;
      for (std::size_t c = 0; c < node.channels.size(); ++c) {
        const int channel = node.channels[c];
        const double v = values_[static_cast<std::size_t>(node.first_value) + c];
        if (is_rotation(channel)) {
          angle = v * kRadiansPerDegree;
          rotation = rotation * rotation_about_axis(file_axis(channel), angle);
        } else {
          position[channel] = v;
        }
      }
      if (type == JointType::kRevolute) {
        key.q[k] = angle;
        continue;
      }
      int kr = k;
      if (type == JointType::kFree) {
        const Vec3 t = scale_ * to_world(position - node.offset);
        for (int a = 0; a < 3; ++a) key.q[k + a] = t[a];
        kr = k + 3;
      }
      Vec3 r = log_so3(rotation);
      if (previous)
        r = nearest_equivalent_rotation_vector(
            r, {(*previous)[kr], (*previous)[kr + 1], (*previous)[kr + 2]});
      for (int a = 0; a < 3; ++a) key.q[kr + a] = r[a];
    }
    clip_.keys.push_back(std::move(key));
  }

  bool finish() {
    switch (state_) {
      case State::kStart:
        return fail("expected 'HIERARCHY' as the first line, the file is empty");
      case State::kHierarchy:
        if (pending_ >= 0)
          return fail("expected '{' after the line of " + describe(pending_) + ", the file ends");
        if (!open_.empty())
          return fail("the file ends inside " + describe(open_.back()) + " (opened at line " +
                      std::to_string(nodes_[static_cast<std::size_t>(open_.back())].line) +
                      "): expected '}' (missing braces)");
        if (nodes_.empty()) return fail("expected a ROOT, the file ends");
        return fail("expected 'MOTION' after the hierarchy, the file ends");
      case State::kFrameCount:
        return fail("expected 'Frames: N' after 'MOTION', the file ends");
      case State::kFrameTime:
        return fail("expected 'Frame Time: SECONDS' after 'Frames:', the file ends");
      case State::kFrames:
        if (frame_index_ < frames_ &&
            (frames_ - frame_index_ > kFrameCountSlack || frame_index_ == 0))
          return fail("the MOTION section ends after " + std::to_string(frame_index_) + " frame" +
                      (frame_index_ == 1 ? "" : "s") + ", but 'Frames: " + std::to_string(frames_) +
                      "' (line " + std::to_string(frames_line_) + ") declares " +
                      std::to_string(frames_) + " (truncated MOTION)");
        if (frame_index_ != frames_)
          model_->notes.push_back(
              std::string(file_) + ":" + std::to_string(frames_line_) + ": 'Frames: " +
              std::to_string(frames_) + "' but " + std::to_string(frame_index_) + " frame lines: " +
              (frame_index_ > frames_ ? "the extra ones ignored" : "the missing frames dropped"));
        return true;
    }
    return true;
  }

  std::string_view text_, file_;
  BvhImportOptions options_;
  int line_ = 0, last_line_ = 0;
  std::vector<std::string_view> tok_;
  std::string error_;
  State state_ = State::kStart;

  // hierarchy
  std::vector<Node> nodes_;
  std::vector<int> open_;  // the blocks whose '}' has not come yet, innermost last
  int pending_ = -1;       // a node whose '{' is expected on the next line
  bool root_done_ = false;
  std::map<std::string, int> names_;  // joint name -> its line
  int value_count_ = 0;               // channels in all, the values per frame line

  // motion
  int frames_ = 0, frames_line_ = 0, frame_index_ = 0;
  double frame_time_ = 0.0, scale_ = 1.0;
  std::vector<double> values_;
  std::optional<Model> model_;
  Clip clip_;
};

}  // namespace

double detect_bvh_scale(double height) {
  if (height <= kMetresUpTo) return 1.0;
  if (height <= kCentimetresUpTo) return 0.01;
  return 0.001;
}

Result<Model> parse_bvh(std::string_view text, std::string_view file_name,
                        const BvhImportOptions& options) {
  return BvhParser(text, file_name, options).run();
}

Result<Model> load_bvh_file(const std::filesystem::path& path, const BvhImportOptions& options) {
  Result<std::string> text = read_file(path);
  if (!text) return make_error(text.error());
  return parse_bvh(*text, path.string(), options);
}

}  // namespace marionette
