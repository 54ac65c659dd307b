// The BVH reader on files that are wrong (each error names its line) and on files that are only
// untidy (read as Blender reads them): cases made from one small valid file. (bvh_test.cpp holds
// the rest, and the lenient spellings.)
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <string_view>
#include <utility>

#include "marionette/formats/bvh.hpp"
#include "marionette/kinematics/pose.hpp"
#include "test_models.hpp"

namespace marionette {
namespace {

// A small valid file whose lines the error cases below change (line numbers in comments).
const char* const kBase =
    "HIERARCHY\n"                                                                 // 1
    "ROOT Hips\n"                                                                 // 2
    "{\n"                                                                         // 3
    "\tOFFSET 0 0 0\n"                                                            // 4
    "\tCHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"  // 5
    "\tJOINT Chest\n"                                                             // 6
    "\t{\n"                                                                       // 7
    "\t\tOFFSET 0 10 0\n"                                                         // 8
    "\t\tCHANNELS 3 Zrotation Xrotation Yrotation\n"                              // 9
    "\t\tEnd Site\n"                                                              // 10
    "\t\t{\n"                                                                     // 11
    "\t\t\tOFFSET 0 10 0\n"                                                       // 12
    "\t\t}\n"                                                                     // 13
    "\t}\n"                                                                       // 14
    "}\n"                                                                         // 15
    "MOTION\n"                                                                    // 16
    "Frames: 2\n"                                                                 // 17
    "Frame Time: 0.04\n"                                                          // 18
    "0 0 0 0 0 0 0 0 0\n"                                                         // 19
    "1 2 3 4 5 6 7 8 9\n";                                                        // 20

std::string with(std::string_view from, std::string_view to) {
  std::string text = kBase;
  const std::size_t at = text.find(from);
  if (at == std::string::npos) ADD_FAILURE() << "not in the base file: " << from;
  return text.replace(at, from.size(), to);
}

TEST(Bvh, TheBaseFileOfTheErrorCasesIsValid) {
  const Result<Model> m = parse_bvh(kBase, "e.bvh");
  ASSERT_TRUE(m.ok()) << m.error();
  EXPECT_EQ(m->clip->keys.size(), 2u);
}

TEST(Bvh, MalformedFilesNameTheLine) {
  struct Case {
    std::string text, error;
  };
  const std::string unknown =
      " (expected ROOT, JOINT, End Site, OFFSET, CHANNELS, '{', '}' or MOTION)";
  const Case cases[] = {
      {with("HIERARCHY\n", ""), "e.bvh:1: expected 'HIERARCHY' as the first line, got 'ROOT Hips'"},
      // bad channel counts
      {with("CHANNELS 3 Zrotation Xrotation Yrotation", "CHANNELS 3 Zrotation Xrotation"),
       "e.bvh:9: 'CHANNELS 3' lists 2 channel names (bad channel count)"},
      {with("CHANNELS 3 Zrotation", "CHANNELS 7 Zrotation"),
       "e.bvh:9: 'CHANNELS 7': a joint has at most 6 channels (3 positions, 3 rotations)"},
      {with("CHANNELS 3 Zrotation", "CHANNELS three Zrotation"),
       "e.bvh:9: expected a channel count after 'CHANNELS', got 'three'"},
      {with("Zrotation Xrotation Yrotation\n\t\tEnd", "Zrotation Wrotation Yrotation\n\t\tEnd"),
       "e.bvh:9: unknown channel 'Wrotation' (expected Xposition, Yposition, Zposition, "
       "Xrotation, Yrotation or Zrotation)"},
      {with("Zrotation Xrotation Yrotation\n\t\tEnd", "Zrotation Xrotation Zrotation\n\t\tEnd"),
       "e.bvh:9: channel 'Zrotation' appears twice"},
      // non-numeric values
      {with("\t\tOFFSET 0 10 0\n\t\tCHANNELS", "\t\tOFFSET 0 ten 0\n\t\tCHANNELS"),
       "e.bvh:8: expected 3 numbers after 'OFFSET', got 'ten'"},
      {with("\t\tOFFSET 0 10 0\n\t\tCHANNELS", "\t\tOFFSET 0 10\n\t\tCHANNELS"),
       "e.bvh:8: expected 3 numbers after 'OFFSET', got 2 values"},
      {with("1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 x 9"),
       "e.bvh:20: frame 2, value 8 (Xrotation of 'Chest'): expected a number, got 'x'"},
      {with("1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8 nan"),
       "e.bvh:20: frame 2, value 9 (Yrotation of 'Chest'): expected a number, got 'nan'"},
      {with("Frame Time: 0.04", "Frame Time: fast"),
       "e.bvh:18: expected 'Frame Time: SECONDS' after 'Frames:', got 'Frame Time: fast'"},
      {with("Frames: 2", "Frames: two"),
       "e.bvh:17: expected 'Frames: N' after 'MOTION', got 'Frames: two'"},
      // unknown keywords
      {with("\tOFFSET 0 0 0\n", "\tOFSET 0 0 0\n"), "e.bvh:4: unknown keyword 'OFSET'" + unknown},
      {with("\t\tEnd Site\n", "\t\tEnd Point\n"), "e.bvh:10: expected 'End Site', got 'End Point'"},
      // missing braces
      {with("\tJOINT Chest\n\t{\n", "\tJOINT Chest\n"),
       "e.bvh:7: expected '{' after the line of joint 'Chest', got 'OFFSET 0 10 0'"},
      {with("\t}\n}\nMOTION", "\t}\nMOTION"),
       "e.bvh:15: expected '}' to close ROOT 'Hips' (opened at line 2) before 'MOTION'"},
      {std::string(kBase).substr(0, std::string(kBase).find("\t\t}\n")),
       "e.bvh:12: the file ends inside the End Site of 'Chest' (opened at line 10): expected '}' "
       "(missing braces)"},
      {with("}\nMOTION", "}\n}\nMOTION"), "e.bvh:16: unexpected '}' (no joint is open)"},
      // truncated MOTION and frame count mismatches
      {with("Frames: 2", "Frames: 8"),
       "e.bvh:20: the MOTION section ends after 2 frames, but 'Frames: 8' (line 17) declares 8 "
       "(truncated MOTION)"},
      {with("Frames: 2", "Frames: 1") +
           "0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n" +
           "0 0 0 0 0 0 0 0 0\n0 0 0 0 0 0 0 0 0\n",
       "e.bvh:25: more frame lines than 'Frames: 1' (line 17) declares, by more than 5 (frame "
       "count "
       "mismatch)"},
      {with("Frames: 2", "Frames: 1") + "0 0 0 0 0 0 0 0\n",
       "e.bvh:21: frame 3 has 8 values, expected 9 (one per channel in HIERARCHY)"},
      {with("1 2 3 4 5 6 7 8 9", "1 2 3 4 5 6 7 8"),
       "e.bvh:20: frame 2 has 8 values, expected 9 (one per channel in HIERARCHY)"},
      {std::string(kBase).substr(0, std::string(kBase).find("Frames:")),
       "e.bvh:16: expected 'Frames: N' after 'MOTION', the file ends"},
      {std::string(kBase).substr(0, std::string(kBase).find("MOTION")),
       "e.bvh:15: expected 'MOTION' after the hierarchy, the file ends"},
      // structure
      {with("JOINT Chest", "JOINT Hips"), "e.bvh:6: joint name 'Hips' already used at line 2"},
      {with("}\nMOTION", "}\nROOT Other\nMOTION"),
       "e.bvh:16: a second ROOT: only one skeleton per file is supported"},
      {with("\t\t\tOFFSET 0 10 0\n", "\t\t\tOFFSET 0 10 0\n\t\t\tCHANNELS 1 Xrotation\n"),
       "e.bvh:13: an End Site has no CHANNELS"},
      {with("\t\tOFFSET 0 10 0\n\t\tCHANNELS", "\t\tCHANNELS"),
       "e.bvh:13: joint 'Chest' (line 6) has no OFFSET"},
      {with("Frame Time: 0.04", "Frame Time: 0"),
       "e.bvh:18: 'Frame Time' must be positive for a motion of 2 frames"},
      {"", "e.bvh:1: expected 'HIERARCHY' as the first line, the file is empty"},
  };
  for (const Case& c : cases) {
    const Result<Model> r = parse_bvh(c.text, "e.bvh");
    ASSERT_FALSE(r.ok()) << "parsed:\n" << c.text;
    EXPECT_EQ(r.error(), c.error);
    EXPECT_EQ(r.error().find('\n'), std::string::npos);  // one line
  }
}

// A MOTION section a few lines longer or shorter than 'Frames:' says loads with a note, as
// Blender reads it: the extra lines are left out, the missing frames dropped.
TEST(Bvh, FrameCountsOffByAFewLinesLoadWithANote) {
  for (const auto& [declared, keys] : {std::pair{1, 2}, {0, 2}, {3, 2}, {7, 2}}) {
    const std::string text = with("Frames: 2", "Frames: " + std::to_string(declared));
    const Result<Model> m = parse_bvh(text, "few.bvh");
    ASSERT_TRUE(m.ok()) << declared << ": " << m.error();
    ASSERT_TRUE(m->clip.has_value());
    // the lines past the declared count are not keys; every frame line present is
    EXPECT_EQ(static_cast<int>(m->clip->keys.size()), std::min(keys, declared)) << declared;
    const std::string& note = m->notes.back();
    EXPECT_NE(note.find("few.bvh:17: 'Frames: " + std::to_string(declared) + "' but 2 frame lines"),
              std::string::npos)
        << note;
    EXPECT_NE(note.find(declared < 2 ? "the extra ones ignored" : "the missing frames dropped"),
              std::string::npos)
        << note;
  }
  // the count as declared: no note about it
  const Result<Model> exact = parse_bvh(kBase, "exact.bvh");
  ASSERT_TRUE(exact.ok());
  for (const std::string& note : exact->notes)
    EXPECT_EQ(note.find("frame lines"), std::string::npos);
}

}  // namespace
}  // namespace marionette
