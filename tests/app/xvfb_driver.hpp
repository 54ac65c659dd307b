// The real-window tests' driver: a marionette window started under a fresh Xvfb, found by its
// title, driven by xdotool lines as a user would drive it, and its --state-out file read back.
#pragma once

#include <gtest/gtest.h>

#include <optional>
#include <string>

#include "json.hpp"
#include "marionette/numerics/math.hpp"
#include "marionette/view/camera.hpp"
#include "run_command.hpp"

namespace marionette::test {

// Whether `program` is on the PATH.
bool have_program(const char* program);

// "X Y" of a pixel as xdotool takes it (whole pixels, as the cursor reports them).
std::string xdotool_pixel(const Vec2& p);

// A JSON array of three numbers as a vector.
Vec3 json_vec3(const Json& v);

// The window's --state-out file: its text (for failure messages) and its JSON.
struct WindowStateFile {
  std::string text;
  Json json;
};

// A fixture whose tests drive real windows: skipped when xvfb-run or xdotool is missing; each test
// has a fresh directory for its files, removed after a test that passed.
class XvfbWindowTest : public ::testing::Test {
 protected:
  // `tag` names the temporary directory; `server_offset` moves this fixture's X server numbers
  // away from the other fixtures' (servers are 100 + (pid + offset) % 800).
  XvfbWindowTest(std::string tag, int server_offset)
      : tag_(std::move(tag)), server_offset_(server_offset) {}

  void SetUp() override;
  void TearDown() override;

  // Runs `actions` (xdotool lines, $WID is the window) against a marionette window started with
  // `args`, under a fresh Xvfb; returns the script's output, which ends in "exit=STATUS" with the
  // window's exit status once it quits.
  CommandResult run_window(const std::string& args, const std::string& actions) const;

  // What the window wrote to stderr during the last run_window ("" if nothing, or no file).
  std::string app_errors() const;

  // The --state-out file at `path`; nullopt, with a test failure saying why, when it cannot be
  // read or is not JSON.
  static std::optional<WindowStateFile> read_state(const std::string& path);

  std::string dir_;

 private:
  std::string tag_;
  int server_offset_ = 0;
};

}  // namespace marionette::test
