// The layers stay layers: every #include under src/, include/ and tests/ crosses only the arrows of
// cmake/layers.cmake, every arrow there is used, the drawings in README.md and report.md show
// exactly that table, and no source or header passes 600 lines. The checks are first tried on
// made-up files, so a forbidden include is known to fail.
#include "layering.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <sstream>

namespace marionette::architecture {
namespace {

namespace fs = std::filesystem;

// Lines a source or header may have (issue 16: split long files by responsibility).
constexpr int kMaxLines = 600;

const fs::path kRoot = MARIONETTE_SOURCE_DIR;

std::string read_text(const fs::path& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

LayerTable real_table() {
  std::vector<std::string> errors;
  LayerTable t = parse_layer_table(read_text(kRoot / "cmake/layers.cmake"), errors);
  for (const std::string& e : errors) ADD_FAILURE() << e;
  return t;
}

std::map<std::string, std::set<std::string>> private_headers_of(
    const std::vector<SourceFile>& files) {
  std::map<std::string, std::set<std::string>> out;
  for (const SourceFile& f : files) {
    if (f.path.rfind("src/", 0) != 0 || fs::path(f.path).extension() != ".hpp") continue;
    if (const std::optional<std::string> l = layer_of(f.path))
      out[fs::path(f.path).filename().string()].insert(*l);
  }
  return out;
}

const char* const kSmallTable = R"(set(MARIONETTE_LAYER_TABLE
  "numerics   :"
  "kinematics : numerics"
  "session    : kinematics numerics"
))";

TEST(LayeringCheck, ReadsTheTable) {
  std::vector<std::string> errors;
  const LayerTable t = parse_layer_table(kSmallTable, errors);
  EXPECT_TRUE(errors.empty());
  EXPECT_EQ(t.order, (std::vector<std::string>{"numerics", "kinematics", "session"}));
  EXPECT_TRUE(t.allows("session", "kinematics"));
  EXPECT_TRUE(t.allows("kinematics", "kinematics"));
  EXPECT_FALSE(t.allows("kinematics", "session"));
}

TEST(LayeringCheck, RefusesATableWhoseArrowPointsUp) {
  std::vector<std::string> errors;
  parse_layer_table("set(MARIONETTE_LAYER_TABLE\n \"a : b\"\n \"b :\"\n)", errors);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].find("a uses 'b', which is not a layer listed before it"), std::string::npos);
}

TEST(LayeringCheck, NamesTheFileAndLineOfAForbiddenInclude) {
  std::vector<std::string> errors;
  const LayerTable t = parse_layer_table(kSmallTable, errors);
  const std::vector<SourceFile> files = {
      {"src/kinematics/dls.cpp",
       "#include \"marionette/kinematics/dls.hpp\"\n\n#include "
       "\"marionette/session/posing.hpp\"\n"},
      {"src/session/posing.cpp", "#include \"marionette/numerics/math.hpp\"\n"}};
  const std::vector<Violation> v = check_includes(t, files, {});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].message.rfind("src/kinematics/dls.cpp:3: kinematics may not include session", 0),
            0u)
      << v[0].message;
}

TEST(LayeringCheck, TestsMayIncludeEveryLayerBelowTheirsButNotAbove) {
  std::vector<std::string> errors;
  const LayerTable t = parse_layer_table(kSmallTable, errors);
  const std::vector<SourceFile> files = {
      {"tests/session/a_test.cpp", "#include \"marionette/numerics/math.hpp\"\n"},
      {"tests/kinematics/b_test.cpp", "#include \"marionette/session/posing.hpp\"\n"}};
  const std::vector<Violation> v = check_includes(t, files, {});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].message.rfind("tests/kinematics/b_test.cpp:1:", 0), 0u) << v[0].message;
}

TEST(LayeringCheck, PrivateHeadersStayInTheirLayer) {
  std::vector<std::string> errors;
  const LayerTable t = parse_layer_table(kSmallTable, errors);
  const std::vector<SourceFile> files = {
      {"src/kinematics/gl.hpp", ""},
      {"src/kinematics/jacobian.cpp", "#include \"gl.hpp\"\n"},
      {"src/session/posing.cpp", "#include \"gl.hpp\"\n"},
      {"tests/session/posing_test.cpp", "#include \"gl.hpp\"\n"}};
  const std::vector<Violation> v = check_includes(t, files, {{"gl.hpp", {"kinematics"}}});
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(
      v[0].message.rfind("src/session/posing.cpp:1: includes \"gl.hpp\", a private header", 0), 0u)
      << v[0].message;
}

TEST(LayeringCheck, FindsAnArrowNobodyUses) {
  std::vector<std::string> errors;
  const LayerTable t = parse_layer_table(kSmallTable, errors);
  const std::vector<std::string> unused =
      unused_arrows(t, {{"src/kinematics/a.cpp", "#include \"marionette/numerics/math.hpp\"\n"},
                        {"src/session/b.cpp", "#include \"marionette/kinematics/a.hpp\"\n"}});
  ASSERT_EQ(unused.size(), 1u);
  EXPECT_NE(unused[0].find("session may use numerics"), std::string::npos) << unused[0];
}

TEST(LayeringCheck, ADrawingMustShowEveryArrow) {
  std::vector<std::string> errors;
  const LayerTable t = parse_layer_table(kSmallTable, errors);
  const std::string good =
      "x\n<!-- layers:begin -->\n```\nsession -> kinematics numerics\nkinematics -> numerics\n"
      "numerics\n```\n<!-- layers:end -->\n";
  EXPECT_TRUE(check_drawing(t, good, "README.md").empty());
  const std::string stale =
      "<!-- layers:begin -->\nsession -> kinematics\nkinematics -> numerics\nnumerics\n"
      "<!-- layers:end -->";
  const std::vector<std::string> e = check_drawing(t, stale, "README.md");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("README.md: the drawing has session -> kinematics"), std::string::npos)
      << e[0];
  EXPECT_FALSE(check_drawing(t, "no drawing", "report.md").empty());
}

// --- the real tree

TEST(Layering, EveryIncludeCrossesOnlyTheTablesArrows) {
  const LayerTable table = real_table();
  const std::vector<SourceFile> files = read_tree(kRoot);
  ASSERT_GT(files.size(), 100u);
  for (const Violation& v : check_includes(table, files, private_headers_of(files)))
    ADD_FAILURE() << v.message;
}

TEST(Layering, EveryArrowOfTheTableIsUsed) {
  for (const std::string& e : unused_arrows(real_table(), read_tree(kRoot))) ADD_FAILURE() << e;
}

TEST(Layering, EverySourceFolderIsALayer) {
  const LayerTable table = real_table();
  for (const char* top : {"src", "include/marionette"}) {
    for (const auto& entry : fs::directory_iterator(kRoot / top)) {
      if (!entry.is_directory()) continue;
      EXPECT_TRUE(table.has(entry.path().filename().string()))
          << top << "/" << entry.path().filename().string() << " is not in cmake/layers.cmake";
    }
  }
  for (const std::string& layer : table.order)
    EXPECT_TRUE(fs::is_directory(kRoot / "src" / layer)) << "no src/" << layer;
}

TEST(Layering, TheReadmeAndReportDrawTheTable) {
  const LayerTable table = real_table();
  for (const char* doc : {"README.md", "report.md"})
    for (const std::string& e : check_drawing(table, read_text(kRoot / doc), doc))
      ADD_FAILURE() << e;
}

TEST(Layering, NoSourceOrHeaderPassesSixHundredLines) {
  for (const SourceFile& f : read_tree(kRoot)) {
    const long lines = std::count(f.text.begin(), f.text.end(), '\n');
    EXPECT_LE(lines, kMaxLines) << f.path << " has " << lines << " lines: split it by job";
  }
}

}  // namespace
}  // namespace marionette::architecture
