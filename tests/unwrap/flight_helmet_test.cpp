// FlightHelmet (../shared/assets/khronos, no TEXCOORD_1) as a user cooks it: glimcook
// bake generates lightmap UVs for its static meshes at a modest density, glimcook verify
// accepts the level, glim-view renders it, and the packed level's split vertices carry
// uv1 that land inside each instance's atlas rectangle. Skips without ../shared.

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <filesystem>

#include "runtime/format/layout.h"
#include "runtime/format/reader.h"
#include "runtime/math/unorm.h"
#include "tests/support/run_tool.h"

using glim::test::runCommand;
using glim::test::readFile;

namespace {

namespace fs = std::filesystem;
using namespace glim;

TEST(FlightHelmet, BakesWithGeneratedLightmapUvsVerifiesAndRenders) {
  const std::string asset = std::string(GLIM_SHARED_DIR) + "/assets/khronos/FlightHelmet/glTF/FlightHelmet.gltf";
  if (!fs::exists(asset)) GTEST_SKIP() << asset << " not found";
  const std::string bin = GLIM_BIN_DIR;
  for (const char* tool : {"glimcook", "glim-view"})
    if (!fs::exists(bin + "/" + tool)) GTEST_SKIP() << tool << " not built";
  const std::string dir = testing::TempDir() + "/flight_helmet";
  fs::create_directories(dir);
  const std::string level = dir + "/helmet.glim";
  // 128 texels/m: the 0.6 m helmet's parts get 1,400 to 15,000 texels each.
  const std::string bake = bin + "/glimcook bake '" + asset + "' -o '" + level +
                           "' --quality draft --texels-per-meter 128 --target pc";
  ASSERT_EQ(runCommand(bake + " > '" + dir + "/bake.txt' 2>&1"), 0) << readFile(dir + "/bake.txt");
  const std::string log = readFile(dir + "/bake.txt");
  EXPECT_NE(log.find("unwrap: mesh 0 'Hose_low' (no TEXCOORD_1)"), std::string::npos) << log;
  EXPECT_NE(log.find("lightmap: on"), std::string::npos) << log;
  ASSERT_EQ(runCommand(bin + "/glimcook verify '" + level + "' > '" + dir + "/verify.txt' 2>&1"), 0) << readFile(dir + "/verify.txt");
  ASSERT_EQ(runCommand(bin + "/glim-view '" + level + "' -o '" + dir + "/helmet.png' --size 160x120 > '" + dir + "/view.txt' 2>&1"), 0)
      << readFile(dir + "/view.txt");
  EXPECT_GT(fs::file_size(dir + "/helmet.png"), 1000u);

  auto loaded = format::loadLevelFile(level);
  ASSERT_TRUE(loaded.ok()) << loaded.message();
  const format::Level& l = *loaded;
  ASSERT_EQ(l.instances.size(), 6u);
  ASSERT_FALSE(l.lightmapPages.empty());
  for (const format::Instance& inst : l.instances) {
    EXPECT_EQ(inst.lighting, format::InstanceLighting::Lightmapped) << inst.name;
    const auto& page = l.lightmapPages[inst.lightmapPage];
    const auto& so = inst.lightmapScaleOffset;
    for (const format::Primitive& p : l.meshes[inst.mesh].primitives) {
      ASSERT_FALSE(p.uv1.empty()) << inst.name << ": the packed level carries the generated uv1";
      const bool isFloat = (p.flags & format::kPrimFloatUv1) != 0;
      // Every vertex's lightmap coordinate lands on the page inside [0, 1].
      for (uint32_t v = 0; v < p.vertexCount; ++v) {
        float u[2];
        if (isFloat) {
          std::memcpy(u, p.uv1.data() + size_t(v) * 8, 8);
        } else {
          uint16_t q[2];
          std::memcpy(q, p.uv1.data() + size_t(v) * 4, 4);
          for (int k = 0; k < 2; ++k) u[k] = math::decodeInRange16(q[k], p.uv1Origin[size_t(k)], p.uv1Extent[size_t(k)]);
        }
        const float px = (u[0] * so[0] + so[2]) * float(page.width), py = (u[1] * so[1] + so[3]) * float(page.height);
        ASSERT_GE(px, 0.0f);
        ASSERT_GE(py, 0.0f);
        ASSERT_LE(px, float(page.width));
        ASSERT_LE(py, float(page.height));
      }
    }
  }
}

}  // namespace
