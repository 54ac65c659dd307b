#include "marionette/session/demo_runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "test_models.hpp"

namespace marionette {
namespace {

constexpr int kFps = 30;
const Viewport kSize{320, 240};

struct Player {
  explicit Player(const char* model = "chain10.model")
      : session(test::load_bundled(model), kSize) {}

  // parses and plays the whole script; "" or the first error
  std::string play(const std::string& body) {
    Result<DemoScript> script = parse_demo_script("marionette-demo 1\n" + body, "t.demo");
    if (!script) return script.error();
    Result<DemoRunner> made =
        DemoRunner::create(*script, session, {kFps, std::filesystem::path(MARIONETTE_MODELS_DIR)});
    if (!made) return made.error();
    frames = made->frame_count();
    while (!made->done()) {
      Result<void> stepped = made->advance();
      if (!stepped) return stepped.error();
      qs.push_back(session.pose().q);
    }
    return "";
  }

  PosingSession session;
  int frames = 0;
  std::vector<std::vector<double>> qs;  // q after each frame
};

std::string pixel_text(const Vec2& p) {
  char text[64];
  std::snprintf(text, sizeof text, "%.3f %.3f", p.x, p.y);
  return text;
}

TEST(DemoRunner, PinsEndWhereTheScriptSays) {
  Player r;
  const std::string error = r.play(
      "mode ik\n"
      "pin tip link10 0 0 0.2\n"
      "move tip to 0.6 0 1.6 over 1\n"
      "wait 2\n");
  ASSERT_EQ(error, "");
  EXPECT_EQ(r.frames, 2 * kFps + 1);
  ASSERT_EQ(r.session.pins().size(), 1u);
  const Vec3 target = r.session.pins()[0].target;
  EXPECT_DOUBLE_EQ(target.x, 0.6);
  EXPECT_DOUBLE_EQ(target.y, 0.0);
  EXPECT_DOUBLE_EQ(target.z, 1.6);
  // and the solver, given a second, took the tip there
  EXPECT_LT(glm::length(r.session.reached(0) - target), 1e-3);
}

TEST(DemoRunner, ArcsAndOffsetsEndWhereTheirGeometrySays) {
  Player r;
  ASSERT_EQ(r.play("mode ik\npin tip link10 0 0 0.2\n"), "");
  const Vec3 start = r.session.pins()[0].target;
  Player arc;
  // half a turn about +y through a centre 0.3 below the target: ends 0.6 below it, then 0.1 in x
  ASSERT_EQ(arc.play("mode ik\npin tip link10 0 0 0.2\n"
                     "move tip arc 0 0 -0.3 0 1 0 180deg over 1\nwait 1\n"
                     "move tip by 0.1 0 0 over 0.5\nwait 0.5\n"),
            "");
  const Vec3 end = arc.session.pins()[0].target;
  EXPECT_NEAR(end.x, start.x + 0.1, 1e-12);
  EXPECT_NEAR(end.y, start.y, 1e-12);
  EXPECT_NEAR(end.z, start.z - 0.6, 1e-12);
}

TEST(DemoRunner, HalfWayThroughAnArcTheTargetIsHalfWayRound) {
  Player r;
  ASSERT_EQ(r.play("mode ik\npin tip link10 0 0 0.2\n"), "");
  const Vec3 start = r.session.pins()[0].target;
  const Vec3 centre = start + Vec3(0.0, 0.0, -0.3);
  Result<DemoScript> script = parse_demo_script(
      "marionette-demo 1\nmode ik\npin tip link10 0 0 0.2\n"
      "move tip arc 0 0 -0.3 0 1 0 180deg over 2\n",
      "t.demo");
  ASSERT_TRUE(script.ok()) << script.error();
  PosingSession session(test::load_bundled("chain10.model"), kSize);
  Result<DemoRunner> runner = DemoRunner::create(*script, session, {kFps, MARIONETTE_MODELS_DIR});
  ASSERT_TRUE(runner.ok()) << runner.error();
  // frames 0..30: the last of them is at 1 s, half of the 2 s arc, a quarter turn about +y
  for (int k = 0; k <= kFps; ++k) ASSERT_TRUE(runner->advance().ok());
  const Vec3 target = session.pins()[0].target;
  EXPECT_NEAR(target.x, centre.x + 0.3, 1e-12);
  EXPECT_NEAR(target.y, centre.y, 1e-12);
  EXPECT_NEAR(target.z, centre.z, 1e-12);
}

TEST(DemoRunner, TheSameScriptPlaysTheSameFrames) {
  const std::string script =
      "mode ik\n"
      "pin tip link10 0 0 0.2\n"
      "move tip by 0.5 0 -0.7 over 0.7\n"
      "wait 0.4\n"
      "pin mid link5 0 0 0.1\n"
      "drag mid by 30 10 over 0.3\n"
      "wait 0.6\n"
      "orbit 40 0 over 0.3\n";
  Player a, b;
  ASSERT_EQ(a.play(script), "");
  ASSERT_EQ(b.play(script), "");
  ASSERT_EQ(a.qs.size(), b.qs.size());
  for (std::size_t k = 0; k < a.qs.size(); ++k) ASSERT_EQ(a.qs[k], b.qs[k]) << "frame " << k;
  EXPECT_NE(a.qs.front(), a.qs.back());  // and something moved
}

TEST(DemoRunner, AClickPinsWhatIsUnderThePixelAndADragMovesItOnScreen) {
  Player probe;
  ASSERT_EQ(probe.play("mode ik\n"), "");
  const Skeleton& s = probe.session.skeleton();
  const int link = s.find_link("link6");
  const Vec3 p = point_world(probe.session.pose(), link, Vec3(0.0, 0.0, 0.1));
  const Vec2 pixel = world_to_pixel(probe.session.camera(), kSize, p).pixel;

  Player r;
  ASSERT_EQ(
      r.play("mode ik\npin a click " + pixel_text(pixel) + "\ndrag a by 25 0 over 0.2\nwait 0.2\n"),
      "");
  ASSERT_EQ(r.session.pins().size(), 1u);
  EXPECT_EQ(r.session.pins()[0].link, link);
  // the drag took the target 25 pixels to the right, at the same height on screen
  const Vec2 moved = world_to_pixel(r.session.camera(), kSize, r.session.pins()[0].target).pixel;
  EXPECT_NEAR(moved.x - pixel.x, 25.0, 0.5);
  EXPECT_NEAR(moved.y - pixel.y, 0.0, 0.5);
  EXPECT_EQ(r.session.dragged_pin(), -1);  // released
}

TEST(DemoRunner, ErrorsNameTheScriptLine) {
  EXPECT_EQ(Player()
                .play("mode ik\npin a click 2 2\n")
                .rfind("t.demo:3: the click at 2 2 hit no part", 0),
            0u);
  EXPECT_EQ(
      Player().play("pin a click 160 120\n").rfind("t.demo:2: a click pins only in ik mode", 0),
      0u);
  EXPECT_EQ(Player()
                .play("mode ik\npin a link99 0 0 0\n")
                .rfind("t.demo:3: the character 'Ten-link planar chain' has no link 'link99'", 0),
            0u);
  EXPECT_EQ(Player().play("model nosuch\n").rfind("t.demo:2: no bundled model named 'nosuch'", 0),
            0u);
  EXPECT_EQ(Player().play("model missing.model\n").rfind("t.demo:2: ", 0), 0u);
  EXPECT_EQ(
      Player().play("wait 1\nwalk\n").rfind("t.demo:3: 'Ten-link planar chain' cannot walk", 0),
      0u);
  EXPECT_EQ(Player()
                .play("mode ik\npin a link10 0 0 0.2\ndrag a by 2 0\n")
                .rfind("t.demo:4: the drag moves the cursor only", 0),
            0u);
}

TEST(DemoRunner, TheBugWalksAndModelsChange) {
  Player r("arm2.model");
  ASSERT_EQ(r.play("model bug\nwalk\nsteer 1\nwait 1\n"), "");
  EXPECT_TRUE(r.session.walking());
  EXPECT_GT(r.session.walk_distance(), 0.0);
  EXPECT_EQ(r.session.skeleton().find_link("left_front_tibia") >= 0 ||
                r.session.skeleton().link_count() > 10,
            true);
}

TEST(DemoRunner, KeysArePlayedBack) {
  Player r;
  ASSERT_EQ(r.play("mode ik\npin tip link10 0 0 0.2\nkey\n"
                   "move tip by 0.5 0 -0.5 over 0.5\nwait 1\nkey\nplayhead 0\nplay\nwait 0.5\n"),
            "");
  EXPECT_EQ(r.session.clip().keys.size(), 2u);
  EXPECT_TRUE(r.session.playing());
}

TEST(DemoRunner, SettingsAreThePanelsSliders) {
  Player r;
  ASSERT_EQ(r.play("ik-steps 20\ndamping 0.01\nzoom 2\n"), "");
  EXPECT_EQ(r.session.ik_steps_per_frame(), 20);
  EXPECT_DOUBLE_EQ(r.session.damping(), 0.01);
  Player fresh;
  EXPECT_LT(r.session.camera().distance, fresh.session.camera().distance);
}

}  // namespace
}  // namespace marionette
