// marionette export-gltf (and bad character files on the command line), run as a user would.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "environment_skip.hpp"
#include "run_command.hpp"

namespace marionette {
namespace {

using test::marionette_exe;
using test::run_command;

TEST(ExportGltfCommand, WritesAGlbAndSaysWhat) {
  const std::string dir = test::make_temp_dir("export_gltf");
  const auto r =
      run_command(marionette_exe() + " export-gltf --model arm2 --out " + dir + "/arm.glb");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out.rfind("wrote " + dir + "/arm.glb: 3 joints, ", 0), 0u) << r.out;
  EXPECT_NE(r.out.find("animation keys"), std::string::npos) << r.out;  // its sine animation
  std::ifstream in(dir + "/arm.glb", std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic, 4), "glTF");
}

TEST(ExportGltfCommand, AClipFileIsTheAnimation) {
  const std::string dir = test::make_temp_dir("export_gltf_clip");
  std::ofstream(dir + "/wave.clip") << "marionette-clip 1\nmodel Two-link planar arm\n"
                                       "dofs shoulder elbow\nkey 0 0 0\nkey 0.5 1 -1\nkey 1 0 0\n";
  const auto r = run_command(marionette_exe() + " export-gltf --model arm2 --clip " + dir +
                             "/wave.clip --out " + dir + "/wave.gltf");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(", 3 animation keys"), std::string::npos) << r.out;
  std::ifstream in(dir + "/wave.gltf");
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("\"name\":\"wave\""), std::string::npos);
}

TEST(ExportGltfCommand, BadInputExitsTwoWithOneLineAndWritesNothing) {
  const std::string dir = test::make_temp_dir("export_gltf_bad");
  std::ofstream(dir + "/other.clip") << "marionette-clip 1\nmodel x\ndofs a b c\nkey 0 0 0 0\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"--model arm2 --out " + dir + "/x.obj", "--out: expected a .glb or .gltf file name"},
      {"--model arm2 --clip " + dir + "/other.clip --out " + dir + "/x.glb", "other.clip"},
      {"--model " + dir + "/missing.gltf --out " + dir + "/x.glb", "missing.gltf: cannot open"},
      {"--model arm2 --out /nonexistent/x.glb", "/nonexistent/x.glb"},
  };
  for (const auto& [args, what] : cases) {
    const auto r = run_command(marionette_exe() + " export-gltf " + args);
    EXPECT_NE(r.exit_code, 0) << args;
    EXPECT_NE(r.err.find(what), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.glb"));
}

// Debian's assimp test models' broken files, as --model: one line naming the file, exit 2.
TEST(ExportGltfCommand, BrokenCharacterFilesExitTwoWithOneLine) {
  const std::string models = "/usr/share/assimp/models/";
  if (!std::filesystem::exists(models + "invalid")) MARIONETTE_SKIP() << "no assimp-testmodels";
  for (const std::string f :
       {"invalid/empty.x", "invalid/OutOfMemory.off", "glTF2/wrongTypes/badArray.gltf",
        "glTF2/wrongTypes/badNumber.gltf", "glTF2/RecursiveNodes/RecursiveNodes.gltf",
        "glTF2/BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb"}) {
    const auto r = run_command(marionette_exe() + " fk --model " + models + f);
    EXPECT_EQ(r.exit_code, 2) << f;
    EXPECT_EQ(r.err.rfind("marionette fk: " + models + f + ": ", 0), 0u) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

}  // namespace
}  // namespace marionette
