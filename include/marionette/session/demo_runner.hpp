// DemoRunner: plays a demo script (demo_script.hpp) on a PosingSession, frame by frame.
//
// Every action goes through the calls the window's mouse and keys make: a pin made by `pin NAME
// click` is a left press and release at that pixel (mouse_down / mouse_up), `drag` is a press on
// the pin's marker, mouse moves and a release, `key` is K (store_key), `play` is P, `walk` is G,
// `steer` and `speed` are the arrow keys, `zoom` the wheel, `orbit` the orbit a right-drag does.
// Only `pin NAME LINK X Y Z` and `move` set what a mouse cannot name exactly (a body point, a
// world target), through add_pin and set_pin_target.
//
// Time is fixed-step: frame k (from 0) shows the script at k / fps seconds, after the actions due
// by then and one session update of 1 / fps seconds, from 0 to the script's duration inclusive.
// Nothing depends on the wall clock, so a script plays the same frames every time. The last frame
// also takes every action still due and ends every timed one, so it shows the script's end state.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "marionette/numerics/result.hpp"
#include "marionette/session/demo_script.hpp"
#include "marionette/session/posing_session.hpp"

namespace marionette {

struct DemoRunnerOptions {
  int fps = 30;  // frames per second
  // Where a bare model name (`model arm2`) is looked up: DIR/NAME.model, .urdf or .bvh. Other
  // names are files, relative to the script's directory.
  std::filesystem::path models_dir;
};

class DemoRunner {
 public:
  // Checks the script against the characters it names (each model loads, each pinned link exists,
  // each walk can walk) with "FILE:LINE: ..." errors, before anything changes in the session. The
  // session must outlive the runner; the script is copied.
  static Result<DemoRunner> create(const DemoScript& script, PosingSession& session,
                                   const DemoRunnerOptions& options);

  // The frames the script takes: its duration times fps, rounded, plus one (the frame at 0 s).
  int frame_count() const { return frame_count_; }
  int frames_done() const { return frame_; }
  bool done() const { return frame_ >= frame_count_; }
  double seconds_per_frame() const { return 1.0 / fps_; }

  // Runs the next frame (actions, timed actions, one session update). Fails with "FILE:LINE: ..."
  // when an action cannot happen in the state the session is in (a click that hits no body).
  Result<void> advance();

 private:
  struct Running;  // a timed action under way

  DemoRunner() = default;
  Result<void> apply(const DemoAction& action, double now);
  Result<void> progress(double now, bool finish_all);
  int pin_index(const std::string& name) const;
  std::string where(const DemoAction& action) const;

  DemoScript script_;
  PosingSession* session_ = nullptr;
  std::map<std::string, Model> models_;  // loaded once, by the name in the script
  int fps_ = 30;
  int frame_count_ = 1;
  int frame_ = 0;
  std::size_t next_action_ = 0;
  std::vector<std::string> pin_names_;  // parallel to session().pins()
  std::vector<std::shared_ptr<Running>> running_;
};

}  // namespace marionette
