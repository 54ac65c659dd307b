// The .demo text format: the parser. The format is documented in docs/demos.md.
#include "marionette/session/demo_script.hpp"

#include <cmath>
#include <map>

#include "marionette/formats/file_io.hpp"
#include "marionette/formats/text.hpp"
#include "marionette/session/posing_session.hpp"

namespace marionette {
namespace {

constexpr int kFormatVersion = 1;
constexpr std::string_view kMagic = "marionette-demo";
// Pixel coordinates a script may name (a click or a drag end), pixels either way.
constexpr double kMaxPixel = 16384.0;
// Arrow-key presses one steer or speed line may stand for.
constexpr int kMaxSteps = 100;
// Wheel steps one zoom line may stand for.
constexpr double kMaxZoomSteps = 100.0;

const char* const kKeywords =
    "model, mode, camera, orbit, zoom, pin, unpin, clear, move, drag, balance, ik-steps, damping, "
    "key, playhead, play, pause, walk, steer, speed, wait";

class Parser {
 public:
  Parser(std::string_view text, std::string_view file) : text_(skip_byte_order_mark(text)) {
    script_.file = std::string(file);
  }

  Result<DemoScript> run() {
    if (!for_each_line(text_, line_, [this](std::string_view line) { return parse_line(line); }))
      return make_error(error_);
    if (!magic_seen_) {
      line_ = 1;
      fail("expected 'marionette-demo 1' as the first line, got an empty file");
      return make_error(error_);
    }
    script_.duration = std::max(script_.duration, clock_);
    return std::move(script_);
  }

 private:
  bool fail(const std::string& what) {
    error_ = script_.file + ":" + std::to_string(line_) + ": " + what;
    return false;
  }

  std::string tok(std::size_t i) const { return i < tok_.size() ? std::string(tok_[i]) : ""; }
  std::string got(std::size_t i) const {
    return i < tok_.size() ? "got " + marionette::quoted(tok_[i]) : "got nothing";
  }

  // exactly n tokens after the keyword (usage names them for the error)
  bool arity(std::size_t n, const std::string& usage) {
    if (tok_.size() == n + 1) return true;
    return fail("expected '" + usage + "', got " + std::to_string(tok_.size() - 1) +
                (tok_.size() == 2 ? " word" : " words") + " after " + marionette::quoted(tok_[0]));
  }

  bool number(std::size_t i, const std::string& what, double& out, bool angle = false) {
    const auto v =
        i < tok_.size() ? (angle ? parse_angle(tok_[i]) : parse_number(tok_[i])) : std::nullopt;
    if (!v || !within_file_range(*v))
      return fail("expected a number for " + what +
                  (angle ? " (radians, or degrees with 'deg')" : "") + ", " + got(i) +
                  (v ? " (numbers in demo files are " + std::string(kFileNumberRange) + ")" : ""));
    out = *v;
    return true;
  }

  bool vec3(std::size_t i, const std::string& what, Vec3& out) {
    return number(i, what + " x", out.x) && number(i + 1, what + " y", out.y) &&
           number(i + 2, what + " z", out.z);
  }

  bool pixel(std::size_t i, Vec2& out) {
    if (!number(i, "the pixel's x", out.x) || !number(i + 1, "the pixel's y", out.y)) return false;
    if (std::abs(out.x) > kMaxPixel || std::abs(out.y) > kMaxPixel)
      return fail("pixel coordinates must be within +-" + std::to_string(int(kMaxPixel)) +
                  ", got " + marionette::quoted(tok_[i]) + " " + marionette::quoted(tok_[i + 1]));
    return true;
  }

  bool seconds(std::size_t i, const std::string& what, double& out) {
    if (!number(i, what + " (seconds)", out)) return false;
    if (out < 0.0) return fail("expected a time of 0 seconds or more for " + what + ", " + got(i));
    if (out > kMaxDemoSeconds)
      return fail(what + " may be at most " + format_number(kMaxDemoSeconds) + " seconds, " +
                  got(i));
    return true;
  }

  bool steps(std::size_t i, const std::string& what, int& out) {
    const bool negative = i < tok_.size() && !tok_[i].empty() && tok_[i][0] == '-';
    const auto n =
        i < tok_.size() ? parse_count(negative ? tok_[i].substr(1) : tok_[i]) : std::nullopt;
    if (!n || *n > kMaxSteps)
      return fail("expected a whole number of " + what + " from -" + std::to_string(kMaxSteps) +
                  " to " + std::to_string(kMaxSteps) + ", " + got(i));
    out = negative ? -*n : *n;
    return true;
  }

  // a trailing "over SECONDS", removed from tok_
  bool take_over(DemoAction& a) {
    if (tok_.size() >= 2 && tok_[tok_.size() - 2] == "over") {
      if (!seconds(tok_.size() - 1, "'over'", a.duration)) return false;
      tok_.resize(tok_.size() - 2);
    } else if (!tok_.empty() && tok_.back() == "over") {
      return fail("expected a duration in seconds after 'over'");
    }
    return true;
  }

  // the pin `name` must exist now
  bool known_pin(std::string_view name) {
    if (pins_.count(std::string(name))) return true;
    std::string why = "no pin named " + marionette::quoted(name);
    if (walking_line_ > 0)
      why += " (the walk started at line " + std::to_string(walking_line_) + " replaced the pins)";
    else
      why += " (pins are made with 'pin NAME ...'; 'model' and 'clear' remove them all)";
    return fail(why);
  }

  bool not_walking(std::string_view what) {
    if (walking_line_ == 0) return true;
    return fail(std::string(what) + " is not possible while walking (started at line " +
                std::to_string(walking_line_) + "; 'walk stop' ends it)");
  }

  void push(DemoAction a) {
    a.line = line_;
    a.start = clock_;
    script_.duration = std::max(script_.duration, a.start + a.duration);
    script_.actions.push_back(std::move(a));
  }

  bool parse_line(std::string_view line) {
    tok_ = split_tokens(line);
    if (tok_.empty()) return true;
    const std::string_view key = tok_[0];
    if (!magic_seen_) {
      if (key != kMagic)
        return fail("expected 'marionette-demo 1' as the first line, got " +
                    marionette::quoted(key));
      if (tok_.size() != 2 || parse_count(tok_[1]) != kFormatVersion)
        return fail("unsupported demo format version " + marionette::quoted(tok(1)) +
                    ", expected " + std::to_string(kFormatVersion));
      magic_seen_ = true;
      return true;
    }
    for (std::string_view t : tok_)
      if (!is_valid_utf8(t)) return fail("the line is not valid UTF-8");
    DemoAction a;
    if (key == "wait") {
      double s = 0.0;
      if (!arity(1, "wait SECONDS") || !seconds(1, "'wait'", s)) return false;
      if (clock_ + s > kMaxDemoSeconds)
        return fail("the script would last longer than " + format_number(kMaxDemoSeconds) +
                    " seconds");
      clock_ += s;
      return true;
    }
    if (key == "model") {
      if (!arity(1, "model NAME|FILE")) return false;
      a.op = DemoOp::kModel;
      a.name = tok(1);
      pins_.clear();
      walking_line_ = 0;
      push(a);
      return true;
    }
    if (key == "mode") {
      if (!arity(1, "mode fk|ik")) return false;
      if (!parse_pose_mode(tok_[1], a.mode))
        return fail("expected 'fk' or 'ik' after 'mode', " + got(1));
      if (a.mode == PoseMode::kForward && !not_walking("'mode fk'")) return false;
      a.op = DemoOp::kMode;
      push(a);
      return true;
    }
    if (key == "camera") return parse_camera(a);
    if (key == "orbit") {
      if (!take_over(a) || !arity(2, "orbit DX DY [over SECONDS]")) return false;
      if (!number(1, "the pixels moved right", a.pixel.x) ||
          !number(2, "the pixels moved down", a.pixel.y))
        return false;
      if (std::abs(a.pixel.x) > kMaxPixel || std::abs(a.pixel.y) > kMaxPixel)
        return fail("an orbit may move at most " + std::to_string(int(kMaxPixel)) + " pixels");
      a.op = DemoOp::kOrbit;
      push(a);
      return true;
    }
    if (key == "zoom") {
      if (!arity(1, "zoom STEPS") || !number(1, "the wheel steps", a.seconds)) return false;
      if (std::abs(a.seconds) > kMaxZoomSteps)
        return fail("expected at most " + format_number(kMaxZoomSteps) + " wheel steps, " + got(1));
      a.op = DemoOp::kZoom;
      push(a);
      return true;
    }
    if (key == "pin") return parse_pin(a);
    if (key == "unpin") {
      if (!arity(1, "unpin NAME") || !not_walking("'unpin'") || !known_pin(tok_[1])) return false;
      a.op = DemoOp::kUnpin;
      a.name = tok(1);
      pins_.erase(a.name);
      push(a);
      return true;
    }
    if (key == "clear") {
      if (!arity(0, "clear") || !not_walking("'clear'")) return false;
      a.op = DemoOp::kClearPins;
      pins_.clear();
      push(a);
      return true;
    }
    if (key == "move") return parse_move(a);
    if (key == "drag") {
      if (!take_over(a) || !arity(4, "drag NAME to PX PY | by DX DY [over SECONDS]")) return false;
      if (tok_[2] != "to" && tok_[2] != "by")
        return fail("expected 'to' or 'by' after the pin's name, " + got(2));
      a.relative = tok_[2] == "by";
      if (!not_walking("'drag'") || !known_pin(tok_[1]) || !pixel(3, a.pixel)) return false;
      if (clock_ < drag_end_)
        return fail("a drag starts at " + format_number(clock_) + " s while the drag of line " +
                    std::to_string(drag_line_) + " runs until " + format_number(drag_end_) +
                    " s (one mouse, one drag at a time)");
      a.op = DemoOp::kDrag;
      a.name = tok(1);
      drag_end_ = clock_ + a.duration;
      drag_line_ = line_;
      push(a);
      return true;
    }
    if (key == "balance") {
      if (!arity(1, "balance off|fixed|support")) return false;
      if (tok_[1] == "off")
        a.balance = BalanceMode::kOff;
      else if (tok_[1] == "fixed")
        a.balance = BalanceMode::kFixed;
      else if (tok_[1] == "support")
        a.balance = BalanceMode::kSupport;
      else
        return fail("expected 'off', 'fixed' or 'support' after 'balance', " + got(1));
      a.op = DemoOp::kBalance;
      push(a);
      return true;
    }
    if (key == "ik-steps") {
      if (!arity(1, "ik-steps N")) return false;
      const auto n = parse_count(tok_[1]);
      if (!n || *n < PosingSession::kMinIkSteps || *n > PosingSession::kMaxIkSteps)
        return fail("expected a whole number of solver steps per frame from " +
                    std::to_string(PosingSession::kMinIkSteps) + " to " +
                    std::to_string(PosingSession::kMaxIkSteps) + ", " + got(1));
      a.op = DemoOp::kIkSteps;
      a.steps = *n;
      push(a);
      return true;
    }
    if (key == "damping") {
      if (!arity(1, "damping DELTA") || !number(1, "the damping delta (metres squared)", a.seconds))
        return false;
      if (!(a.seconds >= PosingSession::kMinDamping && a.seconds <= PosingSession::kMaxDamping))
        return fail("expected a damping delta from " + format_number(PosingSession::kMinDamping) +
                    " to " + format_number(PosingSession::kMaxDamping) + ", " + got(1));
      a.op = DemoOp::kDamping;
      push(a);
      return true;
    }
    if (key == "key") {
      if (!arity(0, "key")) return false;
      a.op = DemoOp::kKey;
      push(a);
      return true;
    }
    if (key == "playhead") {
      if (!arity(1, "playhead SECONDS") || !seconds(1, "the playhead", a.seconds)) return false;
      a.op = DemoOp::kPlayhead;
      push(a);
      return true;
    }
    if (key == "play" || key == "pause") {
      if (!arity(0, std::string(key))) return false;
      a.op = key == "play" ? DemoOp::kPlay : DemoOp::kPause;
      push(a);
      return true;
    }
    if (key == "walk") {
      if (tok_.size() == 2 && tok_[1] == "stop") {
        if (walking_line_ == 0) return fail("'walk stop' without a walk (start one with 'walk')");
        walking_line_ = 0;
        a.op = DemoOp::kWalkStop;
        push(a);
        return true;
      }
      if (!arity(0, "walk' or 'walk stop")) return false;
      if (walking_line_ > 0)
        return fail("already walking (since line " + std::to_string(walking_line_) + ")");
      walking_line_ = line_;
      pins_.clear();  // the walk's pins replace the user's
      a.op = DemoOp::kWalkStart;
      push(a);
      return true;
    }
    if (key == "steer" || key == "speed") {
      const std::string usage = std::string(key) + " STEPS";
      if (!arity(1, usage) ||
          !steps(1, key == "steer" ? "arrow presses (left +)" : "arrow presses (faster +)",
                 a.steps))
        return false;
      if (walking_line_ == 0)
        return fail("'" + std::string(key) + "' steers a walk: start one with 'walk' first");
      a.op = key == "steer" ? DemoOp::kSteer : DemoOp::kSpeed;
      push(a);
      return true;
    }
    return fail("unknown action " + marionette::quoted(key) + " (expected one of: " + kKeywords +
                ")");
  }

  bool parse_camera(DemoAction& a) {
    if (!take_over(a)) return false;
    if (tok_.size() == 2 && tok_[1] == "frame") {
      a.op = DemoOp::kCameraFrame;
      push(a);
      return true;
    }
    if (tok_.size() != 4 && tok_.size() != 7)
      return fail(
          "expected 'camera YAW PITCH DISTANCE [TX TY TZ] [over SECONDS]' or 'camera frame'");
    if (!number(1, "the yaw", a.yaw, true) || !number(2, "the pitch", a.pitch, true) ||
        !number(3, "the distance (metres)", a.distance))
      return false;
    if (std::abs(a.pitch) > OrbitCamera::kMaxPitch)
      return fail("the pitch must be within +-89deg, " + got(2));
    if (!(a.distance > 0.0)) return fail("the distance must be more than 0, " + got(3));
    if (tok_.size() == 7) {
      if (!vec3(4, "the target", a.point)) return false;
      a.has_target = true;
    }
    a.op = DemoOp::kCamera;
    push(a);
    return true;
  }

  bool parse_pin(DemoAction& a) {
    if (!not_walking("'pin'")) return false;
    if (tok_.size() < 2) return fail("expected 'pin NAME LINK X Y Z' or 'pin NAME click PX PY'");
    a.name = tok(1);
    if (pins_.count(a.name))
      return fail("a pin named " + marionette::quoted(a.name) + " exists already (made at line " +
                  std::to_string(pins_[a.name]) + ")");
    if (tok_.size() >= 3 && tok_[2] == "click") {
      if (!arity(4, "pin NAME click PX PY") || !pixel(3, a.pixel)) return false;
      a.op = DemoOp::kPinClick;
    } else {
      if (!arity(5, "pin NAME LINK X Y Z") || !vec3(3, "the body point", a.point)) return false;
      a.op = DemoOp::kPin;
      a.link = tok(2);
    }
    pins_[a.name] = line_;
    push(a);
    return true;
  }

  bool parse_move(DemoAction& a) {
    if (!take_over(a)) return false;
    const std::string usage =
        "move NAME to X Y Z | by DX DY DZ | arc CX CY CZ AX AY AZ ANGLE [over SECONDS]";
    if (tok_.size() < 3) return fail("expected '" + usage + "'");
    if (!not_walking("'move'") || !known_pin(tok_[1])) return false;
    a.name = tok(1);
    if (tok_[2] == "to" || tok_[2] == "by") {
      if (!arity(5, "move NAME " + tok(2) + " X Y Z [over SECONDS]") ||
          !vec3(3, tok_[2] == "to" ? "the target" : "the offset", a.point))
        return false;
      a.op = tok_[2] == "to" ? DemoOp::kMoveTo : DemoOp::kMoveBy;
    } else if (tok_[2] == "arc") {
      if (!arity(9, "move NAME arc CX CY CZ AX AY AZ ANGLE [over SECONDS]") ||
          !vec3(3, "the centre", a.point) || !vec3(6, "the axis", a.axis) ||
          !number(9, "the angle", a.angle, true))
        return false;
      const double length = glm::length(a.axis);
      if (!(length > kMinAxisLength)) return fail("the arc's axis must not be zero");
      a.axis /= length;
      a.op = DemoOp::kMoveArc;
    } else {
      return fail("expected 'to', 'by' or 'arc' after the pin's name, " + got(2));
    }
    push(a);
    return true;
  }

  std::string_view text_;
  DemoScript script_;
  std::vector<std::string_view> tok_;
  std::string error_;
  int line_ = 0;
  bool magic_seen_ = false;
  double clock_ = 0.0;
  std::map<std::string, int> pins_;  // name -> the line that made it
  int walking_line_ = 0;             // the line of the walk under way, or 0
  double drag_end_ = 0.0;
  int drag_line_ = 0;
};

}  // namespace

Result<DemoScript> parse_demo_script(std::string_view text, std::string_view file_name) {
  return Parser(text, file_name).run();
}

Result<DemoScript> load_demo_script(const std::filesystem::path& path) {
  Result<std::string> text = read_file(path);
  if (!text) return make_error(text.error());
  Result<DemoScript> script = parse_demo_script(*text, path.string());
  if (!script) return script;
  script->directory = path.parent_path();
  return script;
}

}  // namespace marionette
