// PosingSession's animator workflow and advanced features, driven as the window drives them:
// keys (K), playback (P), the timeline's edits, undo/redo, the clip file, autosave and recovery,
// balance (B), walking (G), the solver choice and recording (V).
#include "marionette/session/posing_session.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "marionette/formats/clip_file.hpp"
#include "marionette/kinematics/pose.hpp"
#include "marionette/view/picking.hpp"
#include "run_command.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

const Viewport kViewport{800, 600};
constexpr double kFrame = 0.05;  // seconds per update in these tests

// The chain in inverse mode at rest.
PosingSession chain_session() {
  PosingSession s(test::load_bundled("chain10.model"), kViewport);
  s.set_mode(PoseMode::kInverse);
  s.reset_pose();
  return s;
}

std::vector<double> filled(int n, double v) {
  return std::vector<double>(static_cast<std::size_t>(n), v);
}

class TempDir {
 public:
  TempDir() : path_(test::make_temp_dir("animator")) {}
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

TEST(PosingSessionAnimator, KStoresKeysAtTheAdvancingPlayheadAndPPlaysThemInterpolated) {
  PosingSession s = chain_session();
  const int n = s.skeleton().dof_count();
  ASSERT_TRUE(s.set_q(filled(n, 0.1)));
  s.store_key();
  EXPECT_DOUBLE_EQ(s.playhead(), PosingSession::kDefaultKeyStep);
  EXPECT_EQ(s.selected_key(), 0);
  ASSERT_TRUE(s.set_q(filled(n, 0.3)));
  s.set_key_step(0.5);
  s.store_key();
  ASSERT_EQ(s.clip().keys.size(), 2u);
  EXPECT_DOUBLE_EQ(s.clip().keys[0].time, 0.0);
  EXPECT_DOUBLE_EQ(s.clip().keys[1].time, 1.0);
  EXPECT_DOUBLE_EQ(s.playhead(), 1.5);

  // the playhead is past the last key: P plays from the first
  s.toggle_playback();
  ASSERT_TRUE(s.playing());
  EXPECT_DOUBLE_EQ(s.playhead(), 0.0);
  for (int i = 0; i < 5; ++i) s.update(kFrame);  // 0.25 s
  EXPECT_NEAR(s.playhead(), 0.25, 1e-12);
  for (double q : s.pose().q) EXPECT_NEAR(q, 0.15, 1e-9);
  // it loops: 1.1 s is 0.1 s into the clip again
  for (int i = 0; i < 17; ++i) s.update(kFrame);
  EXPECT_NEAR(s.playhead(), 0.1, 1e-9);
  EXPECT_NEAR(s.pose().q[0], 0.12, 1e-9);
  // pausing keeps the pose where playback had it
  s.toggle_playback();
  EXPECT_FALSE(s.playing());
  const std::vector<double> paused = s.pose().q;
  s.update(kFrame);
  EXPECT_EQ(s.pose().q, paused);
}

TEST(PosingSessionAnimator, PlayingWithoutKeysSaysWhy) {
  PosingSession s = chain_session();
  s.toggle_playback();
  EXPECT_FALSE(s.playing());
  EXPECT_NE(s.status().find("no keys"), std::string::npos) << s.status();
}

TEST(PosingSessionAnimator, ScrubbingAndSelectingPoseTheCharacterAndPinsHoldIt) {
  PosingSession s = chain_session();
  const int n = s.skeleton().dof_count();
  ASSERT_TRUE(s.set_q(filled(n, 0.0)));
  s.store_key();
  ASSERT_TRUE(s.set_q(filled(n, 0.4)));
  s.store_key();
  // a pin: after posing from the timeline it holds the new pose instead of pulling it back
  const int tip = s.skeleton().find_link("link10");
  s.add_pin({tip, Vec3(0, 0, 0.2), point_world(s.pose(), tip, Vec3(0, 0, 0.2))});
  s.set_playhead(0.5);
  for (double q : s.pose().q) EXPECT_NEAR(q, 0.2, 1e-9);
  EXPECT_NEAR(s.residual(), 0.0, 1e-12);
  for (int i = 0; i < 10; ++i) s.update(kFrame);
  for (double q : s.pose().q) EXPECT_NEAR(q, 0.2, 1e-6);
  s.select_key(0);
  EXPECT_EQ(s.selected_key(), 0);
  EXPECT_DOUBLE_EQ(s.playhead(), 0.0);
  for (double q : s.pose().q) EXPECT_NEAR(q, 0.0, 1e-12);
  // in forward mode the timeline switches to inverse, so the animation does not overwrite it
  s.set_mode(PoseMode::kForward);
  s.set_playhead(1.0);
  EXPECT_EQ(s.mode(), PoseMode::kInverse);
  for (double q : s.pose().q) EXPECT_NEAR(q, 0.4, 1e-12);
}

TEST(PosingSessionAnimator, KeysMoveDeleteAndReposeAndTheClashesAreRefused) {
  PosingSession s = chain_session();
  const int n = s.skeleton().dof_count();
  for (double v : {0.1, 0.2, 0.3}) {
    ASSERT_TRUE(s.set_q(filled(n, v)));
    s.store_key();
  }
  // key 1 (t = 0) to 2.5 s: it becomes the last, still selected
  ASSERT_TRUE(s.move_key(0, 2.5));
  ASSERT_EQ(s.clip().keys.size(), 3u);
  EXPECT_DOUBLE_EQ(s.clip().keys[2].time, 2.5);
  EXPECT_DOUBLE_EQ(s.clip().keys[2].q[0], 0.1);
  EXPECT_EQ(s.selected_key(), 2);
  // onto another key, negative, non-finite: refused, nothing changes
  EXPECT_FALSE(s.move_key(2, 1.0));
  EXPECT_NE(s.status().find("already at"), std::string::npos) << s.status();
  EXPECT_FALSE(s.move_key(2, -1.0));
  EXPECT_FALSE(s.move_key(2, std::nan("")));
  EXPECT_FALSE(s.move_key(7, 1.0));
  EXPECT_DOUBLE_EQ(s.clip().keys[2].time, 2.5);
  // re-pose: the key takes the current pose
  ASSERT_TRUE(s.set_q(filled(n, 0.7)));
  s.repose_key(0);
  EXPECT_DOUBLE_EQ(s.clip().keys[0].q[0], 0.7);
  s.delete_key(1);
  ASSERT_EQ(s.clip().keys.size(), 2u);
  EXPECT_EQ(s.selected_key(), -1);
  EXPECT_TRUE(check_clip(s.clip(), s.skeleton()));
}

TEST(PosingSessionAnimator, UndoAndRedoKeyEditsAndADragIsOneEdit) {
  EXPECT_FALSE(PosingSession(test::load_bundled("chain10.model"), kViewport).undo());
  PosingSession s = chain_session();
  const int n = s.skeleton().dof_count();
  const int start_depth = s.undo_depth();  // R in chain_session() was one
  ASSERT_TRUE(s.set_q(filled(n, 0.1)));
  s.store_key();
  s.store_key();
  s.delete_key(0);
  ASSERT_EQ(s.clip().keys.size(), 1u);
  EXPECT_EQ(s.undo_depth(), start_depth + 3);
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.clip().keys.size(), 2u);
  ASSERT_TRUE(s.redo());
  EXPECT_EQ(s.clip().keys.size(), 1u);
  ASSERT_TRUE(s.undo());
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.clip().keys.size(), 1u);
  EXPECT_EQ(s.redo_depth(), 2);
  // a new edit drops the redo history
  s.store_key();
  EXPECT_EQ(s.redo_depth(), 0);

  // a drag of the tip, many mouse moves and IK frames: one edit
  s.reset_pose();
  const std::vector<double> before = s.pose().q;
  const int depth = s.undo_depth();
  const int tip = s.skeleton().find_link("link10");
  const Vec2 press =
      world_to_pixel(s.camera(), kViewport, point_world(s.pose(), tip, {0, -0.0215, 0.15})).pixel;
  s.mouse_down(MouseButton::kLeft, press, false);
  ASSERT_EQ(s.pins().size(), 1u);
  for (int i = 1; i <= 10; ++i) {
    s.mouse_move(press + Vec2(-10.0 * i, 4.0 * i));
    s.update(kFrame);
  }
  s.mouse_up(MouseButton::kLeft, press + Vec2(-100, 40));
  for (int i = 0; i < 10; ++i) s.update(kFrame);
  EXPECT_GT(std::abs(s.pose().q[0] - before[0]), 0.01);
  EXPECT_EQ(s.undo_depth(), depth + 1);
  const std::vector<double> dragged = s.pose().q;
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.pose().q, before);
  EXPECT_TRUE(s.pins().empty());
  ASSERT_TRUE(s.redo());
  EXPECT_EQ(s.pose().q, dragged);
  EXPECT_EQ(s.pins().size(), 1u);
  // clearing the pins is an edit too
  s.clear_pins();
  ASSERT_TRUE(s.undo());
  EXPECT_EQ(s.pins().size(), 1u);
}

TEST(PosingSessionAnimator, AnEditGroupIsOneUndoStepAndAnEmptyGroupIsNone) {
  PosingSession s = chain_session();
  s.store_key();
  const int depth = s.undo_depth();
  s.begin_edit();  // a click on the timeline's key without moving it
  s.end_edit();
  EXPECT_EQ(s.undo_depth(), depth);
  s.begin_edit();  // a drag of that key through three times
  ASSERT_TRUE(s.move_key(0, 0.5));
  ASSERT_TRUE(s.move_key(0, 1.5));
  ASSERT_TRUE(s.move_key(0, 2.5));
  s.end_edit();
  EXPECT_EQ(s.undo_depth(), depth + 1);
  ASSERT_TRUE(s.undo());
  EXPECT_DOUBLE_EQ(s.clip().keys[0].time, 0.0);
}

TEST(PosingSessionAnimator, UndoKeepsAtMostTheLimit) {
  PosingSession s = chain_session();
  for (int i = 0; i < PosingSession::kMaxUndo + 20; ++i) s.store_key();
  EXPECT_EQ(s.undo_depth(), PosingSession::kMaxUndo);
}

TEST(PosingSessionAnimator, SaveAndLoadTheClipAndAFailedLoadChangesNothing) {
  TempDir dir;
  PosingSession s = chain_session();
  const int n = s.skeleton().dof_count();
  s.set_clip_path(dir / "walk.clip");
  ASSERT_TRUE(s.set_q(filled(n, 0.25)));
  s.store_key();
  ASSERT_TRUE(s.set_q(filled(n, -0.5)));
  s.store_key();
  EXPECT_TRUE(s.clip_modified());
  ASSERT_TRUE(s.save_clip()) << s.status();
  EXPECT_FALSE(s.clip_modified());
  EXPECT_NE(s.info().find("saved 2 keys"), std::string::npos) << s.info();

  PosingSession t = chain_session();
  t.set_clip_path(dir / "walk.clip");
  ASSERT_TRUE(t.load_clip()) << t.status();
  ASSERT_EQ(t.clip().keys.size(), 2u);
  EXPECT_EQ(t.clip().keys[1].q, s.clip().keys[1].q);
  EXPECT_DOUBLE_EQ(t.clip().keys[1].time, 1.0);
  // Ctrl+Z after a load gives the clip before it back
  ASSERT_TRUE(t.undo());
  EXPECT_TRUE(t.clip().keys.empty());

  // a broken file: one line naming file and line, the clip and pose untouched
  std::ofstream(dir / "broken.clip") << "marionette-clip 1\nmodel x\nnonsense here\n";
  const std::vector<double> q = s.pose().q;
  s.set_clip_path(dir / "broken.clip");
  EXPECT_FALSE(s.load_clip());
  EXPECT_NE(s.status().find("broken.clip:"), std::string::npos) << s.status();
  EXPECT_EQ(s.status().find('\n'), std::string::npos);
  EXPECT_EQ(s.clip().keys.size(), 2u);
  EXPECT_EQ(s.pose().q, q);
  // a clip of another character
  PosingSession arm(test::load_bundled("arm2.model"), kViewport);
  arm.set_clip_path(dir / "walk.clip");
  EXPECT_FALSE(arm.load_clip());
  EXPECT_TRUE(arm.clip().keys.empty());
  // a missing file, and saving where no file can go
  s.set_clip_path(dir / "missing.clip");
  EXPECT_FALSE(s.load_clip());
  s.set_clip_path(dir / "no" / "such" / "dir" / "x.clip");
  EXPECT_FALSE(s.save_clip());
  EXPECT_FALSE(s.status().empty());
}

TEST(PosingSessionAnimator, AutosaveWritesEveryIntervalAndTheNextSessionRestoresIt) {
  TempDir dir;
  const std::filesystem::path state = dir / "state";
  {
    PosingSession s = chain_session();
    s.set_autosave(state, 0.5);
    EXPECT_EQ(s.autosave_file(), state / "chain10.clip");
    s.store_key();
    s.update(0.3);
    EXPECT_FALSE(std::filesystem::exists(s.autosave_file()));
    s.update(0.3);  // 0.6 s: written
    ASSERT_TRUE(std::filesystem::exists(s.autosave_file()));
    Result<Clip> saved = load_clip_file(s.autosave_file(), &s.skeleton());
    ASSERT_TRUE(saved) << saved.error();
    EXPECT_EQ(saved->keys.size(), 1u);
    // unsaved changes since: flushed on exit
    s.store_key();
    s.flush_autosave();
    EXPECT_EQ(load_clip_file(s.autosave_file(), &s.skeleton())->keys.size(), 2u);
  }
  // the next start: an empty clip is replaced by the recovered one (undoable)
  PosingSession t = chain_session();
  t.set_autosave(state, 0.5);
  t.check_recovery();
  ASSERT_EQ(t.clip().keys.size(), 2u);
  EXPECT_NE(t.info().find("restored 2 keys"), std::string::npos) << t.info();
  EXPECT_TRUE(t.clip_modified());
  // a clip already there: the recovery is offered, not forced
  PosingSession u = chain_session();
  u.store_key();
  u.set_autosave(state, 0.5);
  u.check_recovery();
  EXPECT_TRUE(u.recovery_offered());
  EXPECT_EQ(u.clip().keys.size(), 1u);
  ASSERT_TRUE(u.restore_recovery());
  EXPECT_EQ(u.clip().keys.size(), 2u);
  ASSERT_TRUE(u.undo());
  EXPECT_EQ(u.clip().keys.size(), 1u);
  // saving makes the recovery file unnecessary
  t.set_clip_path(dir / "saved.clip");
  ASSERT_TRUE(t.save_clip());
  EXPECT_FALSE(std::filesystem::exists(t.autosave_file()));
  // a damaged recovery file is left alone and reported
  std::ofstream(state / "chain10.clip") << "garbage\n";
  PosingSession v = chain_session();
  v.set_autosave(state, 0.5);
  v.check_recovery();
  EXPECT_TRUE(v.clip().keys.empty());
  EXPECT_NE(v.status().find("autosave not restored"), std::string::npos) << v.status();
  EXPECT_TRUE(std::filesystem::exists(state / "chain10.clip"));
}

TEST(PosingSessionAnimator, AutosaveIsPerCharacterAndFollowsTheNumberKeys) {
  TempDir dir;
  PosingSession s = chain_session();
  s.set_autosave(dir.path(), 60.0);
  s.store_key();
  // switching the character flushes its clip to its own recovery file
  s.set_model(test::load_bundled("arm2.model"));
  EXPECT_TRUE(std::filesystem::exists(dir / "chain10.clip"));
  EXPECT_TRUE(s.clip().keys.empty());
  s.set_model(test::load_bundled("chain10.model"));
  EXPECT_EQ(s.clip().keys.size(), 1u);  // recovered
}

// The humanoid standing with its soles' corners pinned to the floor.
PosingSession standing_humanoid() {
  PosingSession s(test::load_bundled("humanoid.model"), kViewport);
  s.set_mode(PoseMode::kInverse);
  const Skeleton& k = s.skeleton();
  for (const char* foot : {"left_foot", "right_foot"})
    for (const Vec3 p : {Vec3(0.048, -0.19, -0.075), Vec3(0.048, 0.05, -0.075),
                         Vec3(-0.048, -0.19, -0.075), Vec3(-0.048, 0.05, -0.075)}) {
      const int link = k.find_link(foot);
      s.add_pin({link, p, point_world(s.pose(), link, p)});
    }
  return s;
}

TEST(PosingSessionAnimator, BalanceHoldsTheCentreOfMassWhileAHandIsDragged) {
  PosingSession s = standing_humanoid();
  EXPECT_GE(s.support().size(), 4u);
  s.set_balance(BalanceMode::kFixed);  // the panel's choice (B's default is support)
  ASSERT_EQ(s.balance(), BalanceMode::kFixed);
  EXPECT_TRUE(s.show_com());
  const Vec3 start = center_of_mass(s.skeleton(), s.pose());
  const int hand = s.skeleton().find_link("right_hand");
  const Vec3 p = point_world(s.pose(), hand, Vec3(0.0));
  s.add_pin({hand, Vec3(0.0), p});
  const int pin = static_cast<int>(s.pins().size()) - 1;
  for (int i = 1; i <= 40; ++i) {
    ASSERT_TRUE(s.set_pin_target(pin, p + Vec3(0.006 * i, -0.004 * i, 0.003 * i)));
    s.update(kFrame);
  }
  const Vec3 end = center_of_mass(s.skeleton(), s.pose());
  EXPECT_LT(std::hypot(end.x - start.x, end.y - start.y), 1e-4);
  EXPECT_GT(glm::length(s.reached(pin) - p), 0.1);  // the hand did move
  // B again: off, and the COM rows go
  s.toggle_balance();
  EXPECT_EQ(s.balance(), BalanceMode::kOff);
  EXPECT_FALSE(s.solver().constraints().com.enabled);
  // support mode keeps the COM over the feet
  s.set_balance(BalanceMode::kSupport);
  for (int i = 0; i < 10; ++i) s.update(kFrame);
  const Vec3 c = center_of_mass(s.skeleton(), s.pose());
  EXPECT_TRUE(inside_polygon(s.support(), {c.x, c.y}, 0.0));
}

TEST(PosingSessionAnimator, GWalksTheBugAndArrowsSteerOtherCharactersSayWhyNot) {
  PosingSession s(test::load_bundled("bug.model"), kViewport);
  ASSERT_TRUE(s.toggle_walking()) << s.status();
  EXPECT_TRUE(s.walking());
  EXPECT_EQ(s.mode(), PoseMode::kInverse);
  const double speed = s.walk_speed();
  s.change_speed(+1);
  EXPECT_NEAR(s.walk_speed(), speed * PosingSession::kSpeedFactor, 1e-12);
  s.steer(+1);
  EXPECT_NEAR(s.walk_turn_rate(), PosingSession::kTurnStep, 1e-12);
  for (int i = 0; i < 40; ++i) s.update(kFrame);
  EXPECT_GT(s.walk_distance(), 0.5 * speed);
  for (double q : s.pose().q) ASSERT_TRUE(std::isfinite(q));
  // the walker's pins are not the user's: clicks do not add pins, C does not clear them
  const std::size_t walker_pins = s.pins().size();
  s.clear_pins();
  EXPECT_EQ(s.pins().size(), walker_pins);
  ASSERT_TRUE(s.toggle_walking());
  EXPECT_FALSE(s.walking());
  EXPECT_TRUE(s.pins().empty());
  // and the user's state before G comes back with undo
  EXPECT_TRUE(s.undo());

  PosingSession arm(test::load_bundled("arm2.model"), kViewport);
  EXPECT_FALSE(arm.toggle_walking());
  EXPECT_FALSE(arm.walking());
  EXPECT_NE(arm.status().find("walking is not available for"), std::string::npos) << arm.status();
  arm.steer(+1);  // harmless
  arm.update(kFrame);
}

TEST(PosingSessionAnimator, TheHumanoidWalksToo) {
  PosingSession s(test::load_bundled("humanoid.model"), kViewport);
  ASSERT_TRUE(s.toggle_walking()) << s.status();
  for (int i = 0; i < 20; ++i) s.update(kFrame);
  EXPECT_GT(s.walk_distance(), 0.0);
  // Space back to forward mode stops it
  s.toggle_mode();
  EXPECT_FALSE(s.walking());
}

TEST(PosingSessionAnimator, TheChosenSolverPosesAndSaysWhatItCannotDo) {
  PosingSession s = chain_session();
  const int tip = s.skeleton().find_link("link10");
  const Vec3 start = point_world(s.pose(), tip, Vec3(0, 0, 0.2));
  s.add_pin({tip, Vec3(0, 0, 0.2), start + Vec3(0.1, 0.0, -0.05)});
  for (const char* name : {"ccd", "fabrik", "sdls", "transpose", "pinv", "dls"}) {
    ASSERT_TRUE(s.set_solver(name)) << name << ": " << s.status();
    EXPECT_EQ(s.solver_name(), name);
    s.reset_pose();
    for (int i = 0; i < 100; ++i) s.update(kFrame);
    // pinv drops the straight chain's small singular value (the pull along the chain), so it
    // stalls about 47 mm short here; the others reach the target
    EXPECT_LT(s.residual(), std::string(name) == "pinv" ? 0.06 : 0.02) << name;
  }
  // ccd cannot hold the centre of mass: it says so
  ASSERT_TRUE(s.set_solver("ccd"));
  s.set_balance(BalanceMode::kFixed);
  EXPECT_NE(s.solver_limitations().find("ccd"), std::string::npos) << s.solver_limitations();
  s.set_rest_pull(true);
  EXPECT_TRUE(s.rest_pull());
  EXPECT_NE(s.solver_limitations().find("rest pull is dls only"), std::string::npos);
  EXPECT_FALSE(s.set_solver("nonsense"));
  EXPECT_EQ(s.solver_name(), "ccd");
  // fabrik does not apply to a tree
  PosingSession h(test::load_bundled("humanoid.model"), kViewport);
  EXPECT_FALSE(h.set_solver("fabrik"));
  EXPECT_EQ(h.solver_name(), "dls");
  EXPECT_FALSE(h.status().empty());
}

TEST(PosingSessionAnimator, JointWeightsAreClampedAndMakeAJointMoveLess) {
  PosingSession s = chain_session();
  s.set_joint_weight(0, 1e9);
  EXPECT_DOUBLE_EQ(s.joint_weights()[0], PosingSession::kMaxJointWeight);
  s.set_joint_weight(0, -1.0);
  EXPECT_DOUBLE_EQ(s.joint_weights()[0], PosingSession::kMinJointWeight);
  s.set_joint_weight(99, 2.0);  // no such DOF: ignored
  // a heavy base joint moves less than a light one for the same drag
  auto base_motion = [](double weight) {
    PosingSession t = chain_session();
    t.set_joint_weight(0, weight);
    const int tip = t.skeleton().find_link("link10");
    t.add_pin({tip, Vec3(0.0), point_world(t.pose(), tip, Vec3(0.0)) + Vec3(0.05, 0.0, 0.0)});
    for (int i = 0; i < 5; ++i) t.update(kFrame);
    return std::abs(t.pose().q[0]);
  };
  EXPECT_LT(base_motion(10.0), 0.5 * base_motion(1.0));
}

TEST(PosingSessionAnimator, RecordingMakesANewFolderAndNumbersTheFrames) {
  TempDir dir;
  PosingSession s = chain_session();
  s.set_recording_root(dir.path());
  s.toggle_recording();
  ASSERT_TRUE(s.recording()) << s.status();
  EXPECT_EQ(s.recording_dir(), dir / "chain10-rec-001");
  EXPECT_TRUE(std::filesystem::is_directory(s.recording_dir()));
  EXPECT_EQ(s.next_frame_path().filename(), "frame_000001.png");
  EXPECT_EQ(s.next_frame_path().filename(), "frame_000002.png");
  s.toggle_recording();
  EXPECT_FALSE(s.recording());
  EXPECT_NE(s.info().find("recorded 2 frames"), std::string::npos) << s.info();
  s.toggle_recording();
  EXPECT_EQ(s.recording_dir(), dir / "chain10-rec-002");
  s.recording_failed("disk full");
  EXPECT_FALSE(s.recording());
  EXPECT_NE(s.status().find("disk full"), std::string::npos);
  // an unwritable root: recording stays off and says why
  s.set_recording_root(dir / "file");
  std::ofstream(dir / "file") << "x";
  s.toggle_recording();
  EXPECT_FALSE(s.recording());
  EXPECT_NE(s.status().find("cannot record"), std::string::npos) << s.status();
}

}  // namespace
}  // namespace marionette
