#include "marionette/session/demo_script.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include "run_command.hpp"

namespace marionette {
namespace {

Result<DemoScript> parse(const std::string& body) {
  return parse_demo_script("marionette-demo 1\n" + body, "t.demo");
}

TEST(DemoScript, ParsesTimesDurationsAndActions) {
  const Result<DemoScript> s = parse(
      "model chain10          # a comment\n"
      "mode ik\n"
      "pin tip link10 0 0 0.2\n"
      "move tip to 0.5 0 1.5 over 1\n"
      "wait 0.5\n"
      "move tip arc 0 0 -0.3 0 2 0 90deg over 2\n"
      "camera 30deg 10deg 4 0 0 1 over 0.5\n"
      "wait 1\n"
      "drag tip by 40 -20 over 0.25\n"
      "key\n"
      "playhead 0\n"
      "play\n");
  ASSERT_TRUE(s.ok()) << s.error();
  ASSERT_EQ(s->actions.size(), 10u);
  const DemoAction& arc = s->actions[4];
  EXPECT_EQ(arc.op, DemoOp::kMoveArc);
  EXPECT_EQ(arc.line, 7);
  EXPECT_DOUBLE_EQ(arc.start, 0.5);
  EXPECT_DOUBLE_EQ(arc.duration, 2.0);
  EXPECT_DOUBLE_EQ(arc.axis.y, 1.0);  // normalised
  EXPECT_NEAR(arc.angle, kPi / 2, 1e-15);
  EXPECT_DOUBLE_EQ(s->actions[5].yaw, 30.0 * kPi / 180.0);
  EXPECT_TRUE(s->actions[5].has_target);
  EXPECT_TRUE(s->actions[6].relative);
  EXPECT_DOUBLE_EQ(s->actions[6].start, 1.5);
  // the arc ends last: 0.5 + 2
  EXPECT_DOUBLE_EQ(s->duration, 2.5);
}

TEST(DemoScript, DurationIsTheLastWaitWhenLater) {
  const Result<DemoScript> s = parse("wait 1\nwait 0.25\n");
  ASSERT_TRUE(s.ok()) << s.error();
  EXPECT_TRUE(s->actions.empty());
  EXPECT_DOUBLE_EQ(s->duration, 1.25);
}

TEST(DemoScript, BadScriptsNameTheFileLineAndWhatWasExpected) {
  struct Case {
    std::string text;
    std::string message;
  } cases[] = {
      {"", "t.demo:1: expected 'marionette-demo 1' as the first line"},
      {"marionette-demo 2\n", "t.demo:1: unsupported demo format version '2'"},
      {"marionette-demo 1\njump 3\n", "t.demo:2: unknown action 'jump' (expected one of:"},
      {"marionette-demo 1\nmode xk\n", "t.demo:2: expected 'fk' or 'ik' after 'mode', got 'xk'"},
      {"marionette-demo 1\nwait -1\n", "t.demo:2: expected a time of 0 seconds or more"},
      {"marionette-demo 1\nwait soon\n", "t.demo:2: expected a number for 'wait' (seconds)"},
      {"marionette-demo 1\nwait 700\n", "t.demo:2: 'wait' may be at most 600 seconds"},
      {"marionette-demo 1\n\nmove tip to 1 2 3\n", "t.demo:3: no pin named 'tip'"},
      {"marionette-demo 1\npin a l 0 0\n", "t.demo:2: expected 'pin NAME LINK X Y Z', got 4 words"},
      {"marionette-demo 1\npin a l 0 0 nan\n", "t.demo:2: expected a number for the body point z"},
      {"marionette-demo 1\npin a l 0 0 0\npin a l 0 0 0\n",
       "t.demo:3: a pin named 'a' exists already (made at line 2)"},
      {"marionette-demo 1\npin a l 0 0 0\nmove a arc 0 0 0 0 0 0 1\n",
       "t.demo:3: the arc's axis must not be zero"},
      {"marionette-demo 1\npin a l 0 0 0\nmove a to 1 2 3 over\n",
       "t.demo:3: expected a duration in seconds after 'over'"},
      {"marionette-demo 1\npin a l 0 0 0\nmove a up 1 2 3\n",
       "t.demo:3: expected 'to', 'by' or 'arc' after the pin's name, got 'up'"},
      {"marionette-demo 1\npin a l 0 0 0\ndrag a by 5 5 over 1\ndrag a by 5 5\n",
       "t.demo:4: a drag starts at 0 s while the drag of line 3 runs until 1 s"},
      {"marionette-demo 1\ncamera 0 95deg 3\n", "t.demo:2: the pitch must be within +-89deg"},
      {"marionette-demo 1\ncamera 0 0 -3\n", "t.demo:2: the distance must be more than 0"},
      {"marionette-demo 1\ncamera 0 0\n", "t.demo:2: expected 'camera YAW PITCH DISTANCE"},
      {"marionette-demo 1\nsteer 1\n", "t.demo:2: 'steer' steers a walk: start one with 'walk'"},
      {"marionette-demo 1\nwalk\nsteer x\n", "t.demo:3: expected a whole number of arrow presses"},
      {"marionette-demo 1\nwalk\npin a l 0 0 0\n", "t.demo:3: 'pin' is not possible while walking"},
      {"marionette-demo 1\nwalk stop\n", "t.demo:2: 'walk stop' without a walk"},
      {"marionette-demo 1\npin a l 0 0 0\nclear\nunpin a\n", "t.demo:4: no pin named 'a'"},
      {"marionette-demo 1\nbalance on\n", "t.demo:2: expected 'off', 'fixed' or 'support'"},
      {"marionette-demo 1\npin a click 10\n", "t.demo:2: expected 'pin NAME click PX PY'"},
      {"marionette-demo 1\nik-steps 0\n", "t.demo:2: expected a whole number of solver steps"},
      {"marionette-demo 1\nik-steps 51\n", "t.demo:2: expected a whole number of solver steps"},
      {"marionette-demo 1\ndamping 2\n", "t.demo:2: expected a damping delta from 1e-08 to 1"},
      {"marionette-demo 1\nmodel\n", "t.demo:2: expected 'model NAME|FILE', got 0 words"},
      {"marionette-demo 1\nkey 3\n", "t.demo:2: expected 'key', got 1 word after 'key'"},
      {"marionette-demo 1\nmodel \xff\n", "t.demo:2: the line is not valid UTF-8"},
  };
  for (const Case& c : cases) {
    const Result<DemoScript> s = parse_demo_script(c.text, "t.demo");
    ASSERT_FALSE(s.ok()) << c.text;
    EXPECT_EQ(s.error().rfind(c.message, 0), 0u) << c.text << "\n -> " << s.error();
    EXPECT_EQ(s.error().find('\n'), std::string::npos) << s.error();
  }
}

TEST(DemoScript, LoadingAMissingFileSaysWhich) {
  const Result<DemoScript> s = load_demo_script("/nonexistent/x.demo");
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("/nonexistent/x.demo"), std::string::npos) << s.error();
}

TEST(DemoScript, TheBundledScriptsParse) {
  int count = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(std::filesystem::path(MARIONETTE_DEMOS_DIR))) {
    if (entry.path().extension() != ".demo") continue;
    const Result<DemoScript> s = load_demo_script(entry.path());
    EXPECT_TRUE(s.ok()) << s.error();
    ++count;
  }
  EXPECT_GE(count, 1);
}

}  // namespace
}  // namespace marionette
