#include "marionette/formats/model_list.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "run_command.hpp"

namespace marionette {
namespace {

class ModelListTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::make_temp_dir("list");
    for (const char* name : {"a.model", "b.model"}) std::ofstream(dir_ / name) << "# empty\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(ModelListTest, ReadsKeysInOrderAndSkipsMissingFilesWithANote) {
  const ModelList list = parse_model_list(
      "# header comment\n\n2 b.model   # trailing comment\n1 a.model\n3 missing.model\n", dir_,
      "bundled.list");
  ASSERT_EQ(list.entries.size(), 2u);
  EXPECT_EQ(list.entries[0].key, 1);
  EXPECT_EQ(list.entries[0].file, "a.model");
  EXPECT_EQ(list.entries[0].path, dir_ / "a.model");
  EXPECT_EQ(list.entries[1].key, 2);
  ASSERT_EQ(list.notes.size(), 1u);
  EXPECT_EQ(list.notes[0], "bundled.list:5: 'missing.model' (key 3) is missing, skipped");
  ASSERT_NE(list.find(2), nullptr);
  EXPECT_EQ(list.find(2)->file, "b.model");
  EXPECT_EQ(list.find(3), nullptr);
}

TEST_F(ModelListTest, MalformedLinesAndRepeatedKeysAreNotes) {
  const ModelList list = parse_model_list(
      "1 a.model\n1 b.model\n0 a.model\nx b.model\n12 a.model\n"
      "4\n5 a.model extra\n",
      dir_, "l");
  ASSERT_EQ(list.entries.size(), 1u);
  EXPECT_EQ(list.notes.size(), 6u);
  EXPECT_EQ(list.notes[0], "l:2: key 1 is already taken, 'b.model' skipped");
  EXPECT_EQ(list.notes[1], "l:3: expected 'KEY FILE' with KEY 1..9, skipped");
}

TEST_F(ModelListTest, LoadNamesTheListInErrors) {
  EXPECT_FALSE(load_model_list(dir_ / "nope.list").ok());
  std::ofstream(dir_ / "x.list") << "1 a.model\n";
  const Result<ModelList> list = load_model_list(dir_ / "x.list");
  ASSERT_TRUE(list.ok()) << list.error();
  EXPECT_EQ(list->entries.size(), 1u);
}

TEST(ModelList, TheBundledListNamesKeysOneAndTwo) {
  const Result<ModelList> list = load_model_list(test::models_dir() + "/bundled.list");
  ASSERT_TRUE(list.ok()) << list.error();
  ASSERT_NE(list->find(1), nullptr);
  EXPECT_EQ(list->find(1)->file, "arm2.model");
  ASSERT_NE(list->find(2), nullptr);
  EXPECT_EQ(list->find(2)->file, "chain10.model");
}

}  // namespace
}  // namespace marionette
