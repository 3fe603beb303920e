// Every Khronos sample model under ../shared/assets/khronos as a user cooks it, without flags but a
// small lightmap budget (to keep the test short): glimcook bake lightmaps every static instance
// (generating lightmap UVs where the file has none, keeping SheenChair's authored TEXCOORD_1), the
// lightmap is not black where the file brings no light (the default sky lights it),
// glimcook verify accepts the level and glim-view renders it. FlightHelmet, the large one, has its
// own test (flight_helmet_test.cpp). Skips without ../shared.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "runtime/format/reader.h"
#include "tests/support/run_tool.h"

using glim::test::runCommand;
using glim::test::readFile;

namespace {

namespace fs = std::filesystem;
using namespace glim;

class KhronosModel : public testing::TestWithParam<const char*> {};

TEST_P(KhronosModel, BakesWithLightmapsVerifiesAndRenders) {
  const std::string name = GetParam();
  const std::string asset = std::string(GLIM_SHARED_DIR) + "/assets/khronos/" + name + "/glTF/" + name + ".gltf";
  if (!fs::exists(asset)) GTEST_SKIP() << asset << " not found";
  const std::string bin = GLIM_BIN_DIR;
  const std::string dir = testing::TempDir() + "/khronos_" + name;
  fs::create_directories(dir);
  const std::string level = dir + "/" + name + ".glim";
  ASSERT_EQ(runCommand(bin + "/glimcook bake '" + asset + "' -o '" + level + "' --quality draft --lightmap-budget 16384 > '" +
                dir + "/bake.txt' 2>&1"),
            0)
      << readFile(dir + "/bake.txt");
  const std::string log = readFile(dir + "/bake.txt");
  EXPECT_NE(log.find("lightmap: on"), std::string::npos) << log;
  ASSERT_EQ(runCommand(bin + "/glimcook verify '" + level + "' > '" + dir + "/verify.txt' 2>&1"), 0) << readFile(dir + "/verify.txt");
  ASSERT_EQ(runCommand(bin + "/glim-view '" + level + "' -o '" + dir + "/view.png' --size 160x120 > '" + dir + "/view.txt' 2>&1"), 0)
      << readFile(dir + "/view.txt");
  EXPECT_GT(fs::file_size(dir + "/view.png"), 500u);

  auto loaded = format::loadLevelFile(level);
  ASSERT_TRUE(loaded.ok()) << loaded.message();
  ASSERT_FALSE(loaded->instances.empty());
  ASSERT_FALSE(loaded->lightmapPages.empty());
  for (const format::Instance& inst : loaded->instances)
    EXPECT_EQ(inst.lighting, format::InstanceLighting::Lightmapped) << name << ": " << inst.name;
  uint8_t brightest = 0;
  for (const format::LightmapPage& page : loaded->lightmapPages)
    for (size_t i = 0; i < page.image0.size(); i += 4) brightest = std::max(brightest, page.image0[i]);
  // A file that brings no light bakes under the default sky, and says so. (MultiUVTest's only light
  // is its own cube's emission, which no face of the convex cube receives: its lightmap is black,
  // rightly, and the cube shows its emission.)
  if (log.find("the scene brings no light") != std::string::npos) {
    EXPECT_GT(brightest, 16) << name << ": the lightmap's L0 is black";
  }
  if (name == "SheenChair" || name == "Duck") {
    EXPECT_NE(log.find("baking under the default sky"), std::string::npos) << log;
  }
}

INSTANTIATE_TEST_SUITE_P(Assets, KhronosModel,
                         testing::Values("Box", "BoxTextured", "Duck", "EmissiveStrengthTest", "MultiUVTest", "SheenChair"),
                         [](const testing::TestParamInfo<const char*>& i) { return std::string(i.param); });

}  // namespace
