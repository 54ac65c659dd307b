// Demo scripts (.demo): timed actions that drive a PosingSession as a user would, documented in
// docs/demos.md.
//
// A script is read top to bottom with a clock that starts at 0 s: every line happens at the
// clock's time, `wait SECONDS` moves the clock on, and an action with `over SECONDS` (a pin
// moving, a drag, a camera move) runs from its line's time for that long while the following
// lines go on. The script lasts until its last wait or timed action ends.
//
// Loading never returns a half-read script: the result is a whole DemoScript or one error line
// "FILE:LINE: what was expected". What needs the characters (a model that does not load, a link
// the character does not have) is checked by DemoRunner::create (demo_runner.hpp), also with
// FILE:LINE errors.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "marionette/numerics/result.hpp"
#include "marionette/session/modes.hpp"
#include "marionette/view/camera.hpp"

namespace marionette {

enum class DemoOp {
  kModel,        // model NAME|FILE
  kMode,         // mode fk|ik
  kCamera,       // camera YAW PITCH DISTANCE [TX TY TZ] [over S]
  kCameraFrame,  // camera frame [over S]
  kOrbit,        // orbit DX DY [over S]: a right-button drag of DX, DY pixels
  kZoom,         // zoom STEPS: wheel steps
  kPin,          // pin NAME LINK X Y Z
  kPinClick,     // pin NAME click PX PY
  kUnpin,        // unpin NAME
  kClearPins,    // clear
  kMoveTo,       // move NAME to X Y Z [over S]
  kMoveBy,       // move NAME by DX DY DZ [over S]
  kMoveArc,      // move NAME arc CX CY CZ AX AY AZ ANGLE [over S]
  kDrag,         // drag NAME to PX PY | by DX DY [over S]
  kBalance,      // balance off|fixed|support
  kIkSteps,      // ik-steps N: solver steps per frame (the panel's slider)
  kDamping,      // damping DELTA (the panel's slider)
  kKey,          // key
  kPlayhead,     // playhead SECONDS
  kPlay,         // play
  kPause,        // pause
  kWalkStart,    // walk
  kWalkStop,     // walk stop
  kSteer,        // steer STEPS
  kSpeed,        // speed STEPS
};

struct DemoAction {
  DemoOp op = DemoOp::kModel;
  int line = 0;           // in the script file
  double start = 0.0;     // seconds from the start of the script
  double duration = 0.0;  // seconds; 0 = at once
  std::string name;       // the model (kModel) or the pin's name
  std::string link;       // kPin
  // kPin body point; kMoveTo target; kMoveBy offset; kMoveArc centre (offset from the target at
  // the start); kCamera target
  Vec3 point{0.0};
  Vec3 axis{0.0};           // kMoveArc, unit
  double angle = 0.0;       // kMoveArc, radians (right-handed about axis)
  Vec2 pixel{0.0};          // kPinClick, kDrag; kOrbit pixels moved
  double seconds = 0.0;     // kPlayhead; kZoom wheel steps; kDamping delta
  int steps = 0;            // kSteer, kSpeed, kIkSteps
  bool has_target = false;  // kCamera: TX TY TZ given
  bool relative = false;    // kDrag by: pixel is an offset from the pin's marker
  double yaw = 0.0, pitch = 0.0, distance = 0.0;  // kCamera
  PoseMode mode = PoseMode::kForward;             // kMode
  BalanceMode balance = BalanceMode::kOff;        // kBalance
};

struct DemoScript {
  std::string file;                 // the name errors use
  std::filesystem::path directory;  // model files are relative to it ("" for text)
  std::vector<DemoAction> actions;  // in file order (so in start order)
  double duration = 0.0;            // seconds: the end of the last wait or timed action
};

// Scripts may last at most this long, seconds (a typo like `wait 3000` is caught).
inline constexpr double kMaxDemoSeconds = 600.0;

// Parses script text; `file_name` is only used in error messages.
Result<DemoScript> parse_demo_script(std::string_view text, std::string_view file_name);

// Reads a .demo file; model files named in it are relative to its directory.
Result<DemoScript> load_demo_script(const std::filesystem::path& path);

}  // namespace marionette
