// marionette export-bvh, run as a user would: the executable, its output files, stderr and exit
// status.
#include <gtest/gtest.h>

#include <filesystem>

#include "marionette/formats/bvh.hpp"
#include "marionette/formats/clip_file.hpp"
#include "marionette/formats/file_io.hpp"
#include "marionette/formats/model_file.hpp"
#include "marionette/kinematics/pose.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

using test::marionette_exe;
using test::run_command;

// A clip for arm2 (DOF shoulder, elbow) with three evenly spaced keys.
const char* const kArmClip =
    "marionette-clip 1\nmodel Two-link planar arm\ndofs shoulder elbow\n"
    "key 0 0 0\nkey 0.25 0.5 -1\nkey 0.5 1.5 -2\n";

class ExportBvhCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::make_temp_dir("export-bvh");
    ASSERT_TRUE(write_file_atomic(dir_ + "/arm.clip", kArmClip).ok());
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string dir_;
};

TEST_F(ExportBvhCommand, WritesABvhThatImportsBackToTheSameMotion) {
  const std::string out = dir_ + "/arm.bvh";
  const auto r = run_command(marionette_exe() + " export-bvh --model arm2 --clip " + dir_ +
                             "/arm.clip --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_EQ(r.out, "wrote " + out + ": 3 joints, 3 frames of 0.25 s\n");

  const Result<Model> arm = load_model(test::models_dir() + "/arm2.model");
  const Result<Clip> clip = load_clip_file(dir_ + "/arm.clip", &arm->skeleton);
  ASSERT_TRUE(clip.ok()) << clip.error();
  const Result<Model> back = load_model(out);  // by extension: the BVH importer
  ASSERT_TRUE(back.ok()) << back.error();
  ASSERT_TRUE(back->clip.has_value());
  ASSERT_EQ(back->clip->keys.size(), 3u);
  EXPECT_NEAR(back->clip->keys[2].time, 0.5, 1e-12);
  // every joint's world transform, by name, at every frame
  for (std::size_t f = 0; f < 3; ++f) {
    Pose a(arm->skeleton), b(back->skeleton);
    a.q = clip->keys[f].q;
    b.q = back->clip->keys[f].q;
    forward_kinematics(arm->skeleton, a);
    forward_kinematics(back->skeleton, b);
    for (int i = 0; i < arm->skeleton.joint_count(); ++i) {
      const int j = back->skeleton.find_joint(arm->skeleton.joint_name(i));
      ASSERT_GE(j, 0);
      EXPECT_LT(norm(a.world_from_body[i].translation - b.world_from_body[j].translation), 1e-9);
      EXPECT_LT(norm(log_so3(glm::transpose(a.world_from_body[i].rotation) *
                             b.world_from_body[j].rotation)),
                1e-6)
          << "frame " << f << " " << arm->skeleton.joint_name(i);
    }
  }
}

TEST_F(ExportBvhCommand, FpsAndUnits) {
  const std::string out = dir_ + "/arm.bvh";
  const auto r = run_command(marionette_exe() + " export-bvh --model arm2 --clip " + dir_ +
                             "/arm.clip --out " + out + " --fps 10 --units m");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "wrote " + out + ": 3 joints, 6 frames of 0.1 s\n");
  const Result<std::string> text = read_file(out);
  ASSERT_TRUE(text.ok());
  EXPECT_NE(text->find("\t\tOFFSET 0 1 0\n"), std::string::npos) << *text;  // metres
}

TEST_F(ExportBvhCommand, ABvhModelWithItsOwnClipRoundTrips) {
  // import the hand-written BVH, save its motion as a .clip, export both again, import that
  const std::string source = test::test_data_dir() + "/bvh/mixed_orders.bvh";
  const Result<Model> m = load_model(source);
  ASSERT_TRUE(m.ok()) << m.error();
  ASSERT_TRUE(save_clip_file(*m->clip, dir_ + "/mixed.clip").ok());
  const std::string out = dir_ + "/again.bvh";
  const auto r = run_command(marionette_exe() + " export-bvh --model " + source + " --clip " +
                             dir_ + "/mixed.clip --out " + out);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Result<Model> back = load_bvh_file(out);
  ASSERT_TRUE(back.ok()) << back.error();
  EXPECT_EQ(back->skeleton.joint_count(), m->skeleton.joint_count());
  ASSERT_EQ(back->clip->keys.size(), m->clip->keys.size());
  for (std::size_t f = 0; f < m->clip->keys.size(); ++f) {
    Pose a(m->skeleton), b(back->skeleton);
    a.q = m->clip->keys[f].q;
    b.q = back->clip->keys[f].q;
    forward_kinematics(m->skeleton, a);
    forward_kinematics(back->skeleton, b);
    for (int i = 0; i < m->skeleton.joint_count(); ++i)
      EXPECT_LT(norm(a.world_from_body[i].translation - b.world_from_body[i].translation), 1e-9)
          << "frame " << f << " " << m->skeleton.joint_name(i);
  }
}

TEST_F(ExportBvhCommand, BadInputExitsTwoWithOneLine) {
  ASSERT_TRUE(write_file_atomic(dir_ + "/other.clip",
                                "marionette-clip 1\nmodel Chain\ndofs j1 j2\nkey 0 0 0\n")
                  .ok());
  ASSERT_TRUE(write_file_atomic(dir_ + "/broken.clip",
                                "marionette-clip 1\nmodel Arm\ndofs shoulder elbow\nkey 0 0\n")
                  .ok());
  const std::string clip = " --clip " + dir_ + "/arm.clip";
  const std::string out = " --out " + dir_ + "/x.bvh";
  struct Case {
    std::string args, message;
  };
  const Case cases[] = {
      {"--model /nonexistent/m.model" + clip + out,
       "marionette export-bvh: /nonexistent/m.model: cannot open (No such file or directory)\n"},
      {"--model arm2 --clip " + dir_ + "/other.clip" + out,
       "marionette export-bvh: " + dir_ +
           "/other.clip:3: DOF 0 is 'j1' in the clip but 'shoulder' in the model 'Two-link "
           "planar arm'\n"},
      {"--model arm2 --clip " + dir_ + "/broken.clip" + out,
       "marionette export-bvh: " + dir_ +
           "/broken.clip:4: expected 3 numbers after 'key' (the time, then 2 values, one per "
           "DOF), got 2\n"},
      {"--model arm2 --clip " + dir_ + "/none.clip" + out,
       "marionette export-bvh: " + dir_ + "/none.clip: cannot open (No such file or directory)\n"},
      {"--model arm2" + clip + out + " --fps 0",
       "marionette export-bvh: --fps: expected a positive number of frames per second, got '0'\n"},
      {"--model arm2" + clip + out + " --units feet",
       "marionette export-bvh: --units: expected cm, mm or m, got 'feet'\n"},
      {"--model arm2" + out,
       "marionette export-bvh: missing required option '--clip CLIP' (see 'marionette "
       "export-bvh --help')\n"},
  };
  for (const Case& c : cases) {
    const auto r = run_command(marionette_exe() + " export-bvh " + c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args;
    EXPECT_EQ(r.err, c.message) << c.args;
    EXPECT_EQ(r.out, "");
  }
  EXPECT_FALSE(std::filesystem::exists(dir_ + "/x.bvh"));  // nothing written on any error
  // a file that cannot be written is a failure to write (exit 1), not bad input
  const auto r = run_command(marionette_exe() + " export-bvh" + clip +
                             " --model arm2 --out /nonexistent/dir/x.bvh");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err,
            "marionette export-bvh: /nonexistent/dir/x.bvh: cannot write (No such file or "
            "directory)\n");
  EXPECT_EQ(r.out, "");
}

TEST_F(ExportBvhCommand, HelpAndListing) {
  const auto help = run_command(marionette_exe() + " export-bvh --help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("--clip CLIP"), std::string::npos) << help.out;
  EXPECT_NE(help.out.find("--units UNIT"), std::string::npos) << help.out;
  const auto list = run_command(marionette_exe() + " --help");
  EXPECT_NE(list.out.find("  export-bvh write a clip"), std::string::npos) << list.out;
}

}  // namespace
}  // namespace marionette
