// The animator alone, on a synthetic chain it is lent as the session lends it: keys at the
// advancing playhead, playback's loop, the undo history's snapshots and edit groups.
#include "marionette/session/animator.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "keyed_chain.hpp"

namespace marionette {
namespace {

using Keyed = test::KeyedChain;

TEST(Animator, KeysGoAtTheAdvancingPlayheadAndAKeyAtTheSameTimeIsReplaced) {
  Keyed k;
  k.set_q(0.1);
  k.animator.store_key(k.character(), k.line);
  EXPECT_DOUBLE_EQ(k.animator.playhead(), Animator::kDefaultKeyStep);
  k.set_q(0.2);
  k.animator.store_key(k.character(), k.line);
  ASSERT_EQ(k.animator.clip().keys.size(), 2u);
  EXPECT_EQ(k.animator.selected_key(), 1);
  EXPECT_NE(k.line.info().find("key 2 of 2"), std::string::npos) << k.line.info();
  // back to the first key's time: its pose is replaced, no key is added
  EXPECT_FALSE(k.animator.set_playhead(std::nan("")));
  EXPECT_TRUE(k.animator.set_playhead(0.0));
  k.set_q(0.3);
  k.animator.store_key(k.character(), k.line);
  ASSERT_EQ(k.animator.clip().keys.size(), 2u);
  EXPECT_DOUBLE_EQ(k.animator.clip().keys[0].q[0], 0.3);
  // the playhead stays within [0, kMaxKeyTime]
  k.animator.set_playhead(-5.0);
  EXPECT_DOUBLE_EQ(k.animator.playhead(), 0.0);
  k.animator.set_playhead(1e9);
  EXPECT_DOUBLE_EQ(k.animator.playhead(), Animator::kMaxKeyTime);
}

TEST(Animator, MovingAKeyOntoAnotherOrOutOfRangeIsRefused) {
  Keyed k;
  k.animator.store_key(k.character(), k.line);  // at 0
  k.animator.store_key(k.character(), k.line);  // at 1
  EXPECT_FALSE(k.animator.move_key(k.character(), 0, 1.0, k.line));
  EXPECT_NE(k.line.status().find("key 2 is already at 1.00 s"), std::string::npos)
      << k.line.status();
  EXPECT_FALSE(k.animator.move_key(k.character(), 0, -1.0, k.line));
  EXPECT_FALSE(k.animator.move_key(k.character(), 5, 2.0, k.line));
  ASSERT_TRUE(k.animator.move_key(k.character(), 0, 2.5, k.line));
  EXPECT_DOUBLE_EQ(k.animator.clip().keys[1].time, 2.5);  // kept sorted
  EXPECT_EQ(k.animator.selected_key(), 1);                // the moved key, selected
}

TEST(Animator, PlaybackLoopsOverTheKeysAndNeedsKeysAndNoWalker) {
  Keyed k;
  EXPECT_FALSE(k.animator.play(false, k.line));
  EXPECT_NE(k.line.status().find("no keys to play"), std::string::npos);
  k.set_q(0.0);
  k.animator.store_key(k.character(), k.line);  // at 0
  k.set_q(1.0);
  k.animator.store_key(k.character(), k.line);  // at 1
  EXPECT_FALSE(k.animator.play(true, k.line));
  EXPECT_NE(k.line.status().find("stop walking"), std::string::npos);
  // the playhead is past the last key: playback starts at the first
  ASSERT_TRUE(k.animator.play(false, k.line));
  EXPECT_DOUBLE_EQ(k.animator.playhead(), 0.0);
  ASSERT_TRUE(k.animator.advance(0.75));
  ASSERT_TRUE(k.animator.advance(0.5));
  EXPECT_NEAR(k.animator.playhead(), 0.25, 1e-12);  // 1.25 wrapped over the 1 s clip
  k.animator.pose_at_playhead(k.skeleton, k.pose);
  EXPECT_NEAR(k.pose.q[0], 0.25, 1e-12);
  k.animator.pause();
  EXPECT_FALSE(k.animator.advance(0.1));
  EXPECT_NEAR(k.animator.playhead(), 0.25, 1e-12);
}

TEST(Animator, UndoRestoresTheClipThePoseAndThePinsAndRedoReapplies) {
  Keyed k;
  k.set_q(0.2);
  const Vec3 tip_before = k.pose.world_from_body[2].translation;
  k.pins.push_back({2, Vec3(0.0), Vec3(1.0, 2.0, 3.0)});
  k.animator.checkpoint(k.character());  // before the changes below
  k.set_q(0.6);
  k.pins.clear();
  k.animator.store_key(k.character(), k.line);
  ASSERT_EQ(k.animator.undo_depth(), 2);
  ASSERT_TRUE(k.animator.undo(k.character(), k.line));  // the key
  EXPECT_TRUE(k.animator.clip().keys.empty());
  EXPECT_EQ(k.animator.selected_key(), -1);
  ASSERT_TRUE(k.animator.undo(k.character(), k.line));  // the pose and the pins
  EXPECT_DOUBLE_EQ(k.pose.q[0], 0.2);
  EXPECT_LT(norm(k.pose.world_from_body[2].translation - tip_before), 1e-12);  // posed
  ASSERT_EQ(k.pins.size(), 1u);
  EXPECT_EQ(k.pins[0].target, Vec3(1.0, 2.0, 3.0));
  EXPECT_FALSE(k.animator.undo(k.character(), k.line));
  ASSERT_TRUE(k.animator.redo(k.character(), k.line));
  ASSERT_TRUE(k.animator.redo(k.character(), k.line));
  EXPECT_EQ(k.animator.clip().keys.size(), 1u);
  EXPECT_DOUBLE_EQ(k.pose.q[0], 0.6);
  EXPECT_TRUE(k.pins.empty());
  // a new edit clears what could be redone
  ASSERT_TRUE(k.animator.undo(k.character(), k.line));
  k.animator.delete_key(k.character(), 0);  // no key any more: nothing to record
  EXPECT_TRUE(k.animator.can_redo());
  k.animator.checkpoint(k.character());
  EXPECT_FALSE(k.animator.can_redo());
}

TEST(Animator, AnEditGroupIsOneStepTheStateAtItsStartAndAnEmptyGroupIsNone) {
  Keyed k;
  k.set_q(0.1);
  k.animator.begin_edit(k.character());
  k.set_q(0.4);  // changed before the group's first checkpoint: still undone
  k.animator.checkpoint(k.character());
  k.animator.store_key(k.character(), k.line);
  k.animator.end_edit();
  EXPECT_EQ(k.animator.undo_depth(), 1);
  k.animator.begin_edit(k.character());
  k.animator.end_edit();
  EXPECT_EQ(k.animator.undo_depth(), 1);
  ASSERT_TRUE(k.animator.undo(k.character(), k.line));
  EXPECT_DOUBLE_EQ(k.pose.q[0], 0.1);
  EXPECT_TRUE(k.animator.clip().keys.empty());
}

TEST(Animator, TheHistoryKeepsAtMostTheLimitAndANewCharacterClearsIt) {
  Keyed k;
  for (int i = 0; i < Animator::kMaxUndo + 10; ++i) k.animator.checkpoint(k.character());
  EXPECT_EQ(k.animator.undo_depth(), Animator::kMaxUndo);
  k.animator.store_key(k.character(), k.line);
  const long revision = k.animator.revision();
  EXPECT_GT(revision, 0);
  k.animator.reset(k.skeleton);
  EXPECT_EQ(k.animator.undo_depth(), 0);
  EXPECT_TRUE(k.animator.clip().keys.empty());
  EXPECT_EQ(k.animator.revision(), 0);
  EXPECT_DOUBLE_EQ(k.animator.playhead(), 0.0);
}

}  // namespace
}  // namespace marionette
