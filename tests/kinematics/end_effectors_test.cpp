#include "marionette/kinematics/end_effectors.hpp"

#include <gtest/gtest.h>

#include "test_models.hpp"

namespace marionette {
namespace {

TEST(EndEffectors, ChainTipIsTheLastCapsuleEnd) {
  const Model m = test::load_bundled("chain10.model");
  const std::vector<EndEffector> e = end_effectors(m.skeleton);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].link, m.skeleton.find_link("link10"));
  EXPECT_EQ(e[0].p_body, Vec3(0, 0, 0.2));
}

TEST(EndEffectors, ArmTipAndTreeLeaves) {
  const Model arm = test::load_bundled("arm2.model");
  const std::vector<EndEffector> e = end_effectors(arm.skeleton);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].link, arm.skeleton.find_link("forearm"));
  EXPECT_EQ(e[0].p_body, Vec3(0.7, 0, 0));
  // the mixed tree's leaves are the knee and the finger (the tool is not a leaf)
  const Skeleton tree = test::make_mixed_tree();
  const std::vector<EndEffector> leaves = end_effectors(tree);
  ASSERT_EQ(leaves.size(), 2u);
  EXPECT_EQ(leaves[0].link, tree.find_link("knee_link"));
  EXPECT_EQ(leaves[1].link, tree.find_link("finger_link"));
  EXPECT_NEAR(norm(leaves[1].p_body - Vec3(-0.1, 0, 0)), 0.0, 1e-15);
}

TEST(EndEffectors, EveryBundledModelHasOne) {
  for (const std::string& path : test::bundled_model_paths()) {
    const std::string file = path.substr(path.find_last_of('/') + 1);
    const Model m = test::load_bundled(file);
    const std::vector<EndEffector> e = end_effectors(m.skeleton);
    EXPECT_FALSE(e.empty()) << file;
    for (const EndEffector& x : e) EXPECT_TRUE(m.skeleton.children(x.link).empty()) << file;
  }
}

}  // namespace
}  // namespace marionette
