// Hard cases of the static-shadow bake: all lit, all shadowed, an edge through a texel
// centre, grazing sun (no acne), a concave corner; option errors; the --dump images.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cooker/shadow/static_shadow_format.h"
#include "tests/support/scene_builders.h"
#include "tests/support/shadow_scenes.h"

namespace {

using namespace glim;
using namespace glim::cook;
using namespace glim::test;


Result<ShadowDistanceField> bake(const Scene& s, const ShadowBake& b, ShadowMapOptions mo, DistanceFieldOptions o = {}) {
  auto map = renderSunShadowMap(s, mo);
  if (!map) return map.error();
  return bakeShadowDistanceField(s, b.texels, &*map, b.capture.get(), o);
}

ShadowMapOptions mapOf(int resolution) {
  ShadowMapOptions mo;
  mo.resolution = resolution;
  return mo;
}

// Min and max DF over the valid texels of page 0.
std::pair<int, int> validRange(const ShadowBake& b, const std::vector<uint8_t>& df) {
  int lo = 255, hi = 0;
  for (size_t i = 0; i < df.size(); ++i)
    if (b.texels.pages[0].texels[i].valid()) lo = std::min(lo, int(df[i])), hi = std::max(hi, int(df[i]));
  return {lo, hi};
}

TEST(ShadowCases, AllLitIsFullyLit) {
  Scene s;
  addShadowGround(s, 4.0f);
  addSun(s, {0.3f, -1.0f, 0.2f});
  ShadowBake b = prepareShadowBake(s);
  auto df = bake(s, b, mapOf(512));
  ASSERT_TRUE(df.ok()) << df.message();
  EXPECT_EQ(validRange(b, df->pages[0]), std::make_pair(255, 255));
  EXPECT_EQ(df->stats.edgeTexels, 0u);
}

TEST(ShadowCases, AllShadowedIsFullyShadowedAndDilatedSo) {
  Scene s;
  addShadowGround(s, 4.0f);
  addPlate(s, -6.0f, 6.0f, 2.0f, 6.0f);
  addSun(s, {0.0f, -1.0f, 0.0f});
  ShadowBake b = prepareShadowBake(s);
  auto df = bake(s, b, mapOf(512));
  ASSERT_TRUE(df.ok()) << df.message();
  EXPECT_EQ(validRange(b, df->pages[0]), std::make_pair(0, 0));
  // The ring of padding texels just outside the chart is dilated from it (not left lit).
  const AtlasEntry& e = b.atlas.entries[0];
  const int size = b.texels.pages[0].size;
  if (e.x > 0) {
    EXPECT_EQ(df->pages[0][size_t(e.y + 1) * size_t(size) + size_t(e.x - 1)], 0);
  }
  if (e.x + e.width < size) {
    EXPECT_EQ(df->pages[0][size_t(e.y + 1) * size_t(size) + size_t(e.x + e.width)], 0);
  }
}

TEST(ShadowCases, EdgeExactlyThroughATexelCentre) {
  Scene ground;
  addShadowGround(ground, 6.0f);
  ShadowBake g = prepareShadowBake(ground);
  const AtlasEntry& e = g.atlas.entries[0];
  const int size = g.texels.pages[0].size;
  const int row = e.y + e.height / 2, column = e.x + e.width / 2;
  const size_t centre = size_t(row) * size_t(size) + size_t(column);
  const float x = g.texels.pages[0].texels[centre].position.x;

  Scene s = ground;
  addPlate(s, -8.0f, x, 2.0f, 8.0f);  // sun straight down: the edge is the plate's
  addSun(s, {0.0f, -1.0f, 0.0f});
  ShadowBake b = prepareShadowBake(s);
  auto df = bake(s, b, mapOf(4096));
  ASSERT_TRUE(df.ok()) << df.message();
  EXPECT_NEAR(int(df->pages[0][centre]), 128, 2) << "d = 0 encodes as 0.5";
  EdgeError err = measureEdge(b.texels, b.atlas.entries[0], df->pages[0], x);
  EXPECT_EQ(err.rowsWithout, 0);
  EXPECT_LT(err.maxTexels, 0.25f);
}

TEST(ShadowCases, GrazingSunLeavesALitSlopeLit) {
  for (float cosine : {0.1f, 0.03f}) {
    Scene s;
    addShadowGround(s, 4.0f);
    addSun(s, {std::sqrt(1.0f - cosine * cosine), -cosine, 0.0f});  // n·l = cosine on the ground
    ShadowBake b = prepareShadowBake(s);
    for (int resolution : {256, 2048}) {
      auto df = bake(s, b, mapOf(resolution));
      ASSERT_TRUE(df.ok()) << df.message();
      EXPECT_EQ(validRange(b, df->pages[0]).first, 255) << "n·l " << cosine << ", map " << resolution;
    }
    // The bias is what keeps it clean: without it half the lookups fall behind their own surface.
    ShadowMapOptions unbiased = mapOf(256);
    unbiased.constantBias = 0.0f;
    unbiased.slopeBias = 0.0f;
    auto acne = bake(s, b, unbiased);
    ASSERT_TRUE(acne.ok());
    EXPECT_LT(validRange(b, acne->pages[0]).first, 200) << "n·l " << cosine;
  }
}

TEST(ShadowCases, ConcaveCornerSamplesInsideTheWallAreLeftOut) {
  // Sun travelling +x lights the wall's x = 2 face and the ground in front of it; the DF squares
  // of ground texels near the wall's foot reach into the wall, where the map says "shadow".
  Scene s;
  s.sourcePath = "corner.gltf";
  addShadowGround(s, 6.0f);
  addSolidBox(s, {2.0f, 0.0f, -8.0f}, {3.0f, 3.0f, 8.0f});
  addSun(s, {0.5f, -1.0f, 0.0f});
  ShadowBake b = prepareShadowBake(s);
  DistanceFieldOptions clipped, unclipped;
  unclipped.clipHiddenSamples = false;
  auto withClip = bake(s, b, mapOf(2048), clipped);
  auto withoutClip = bake(s, b, mapOf(2048), unclipped);
  ASSERT_TRUE(withClip.ok() && withoutClip.ok());
  int clipMin = 255, noClipMax = 0, texels = 0;
  const TexelPage& page = b.texels.pages[0];
  for (size_t i = 0; i < page.texels.size(); ++i) {
    const LightmapTexel& t = page.texels[i];
    if (!t.valid() || t.position.x < 1.8f || t.position.x > 1.95f || std::fabs(t.position.z) > 5.0f) continue;
    ++texels;
    clipMin = std::min(clipMin, int(withClip->pages[0][i]));
    noClipMax = std::max(noClipMax, int(withoutClip->pages[0][i]));
  }
  ASSERT_GT(texels, 10);
  EXPECT_GE(clipMin, 254) << "lit ground at the foot of a lit wall stays fully lit";
  EXPECT_LT(noClipMax, 250) << "without clipping, the wall's inside plants a boundary at its foot";
  EXPECT_GT(withClip->stats.hiddenSamples, 0u);
  // Behind the wall (x ∈ (3, 4.5)) the ground is in the wall's shadow either way.
  for (size_t i = 0; i < page.texels.size(); ++i) {
    const LightmapTexel& t = page.texels[i];
    if (t.valid() && t.position.x > 3.3f && t.position.x < 4.2f && std::fabs(t.position.z) < 5.0f) {
      EXPECT_LT(int(withClip->pages[0][i]), 128) << t.position.x;
    }
  }
}

TEST(ShadowCases, BadOptionsAreErrorsNamingTheFile) {
  Scene s;
  s.sourcePath = "/levels/yard.gltf";
  addShadowGround(s, 2.0f);
  addSun(s, {0, -1, 0});
  ShadowBake b = prepareShadowBake(s);
  auto map = renderSunShadowMap(s, mapOf(64));
  ASSERT_TRUE(map.ok());
  for (int grid : {3, 17}) {
    DistanceFieldOptions o;
    o.gridSamples = grid;
    auto r = bakeShadowDistanceField(s, b.texels, &*map, b.capture.get(), o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.message().find("yard.gltf: static shadow: grid samples"), std::string::npos) << r.message();
  }
  DistanceFieldOptions o;
  o.squareSize = 0.0f;
  EXPECT_FALSE(bakeShadowDistanceField(s, b.texels, &*map, b.capture.get(), o).ok());
  EXPECT_FALSE(bakeShadowDistanceField(s, b.texels, nullptr, b.capture.get(), {}).ok()) << "map mode, no map";
  EXPECT_FALSE(bakeShadowDistanceField(s, b.texels, &*map, nullptr, {}).ok()) << "clipping, no capture";
  DistanceFieldOptions noClip;
  noClip.clipHiddenSamples = false;
  EXPECT_TRUE(bakeShadowDistanceField(s, b.texels, &*map, nullptr, noClip).ok());
  noClip.mode = DistanceFieldOptions::Mode::Rays;
  EXPECT_FALSE(bakeShadowDistanceField(s, b.texels, nullptr, nullptr, noClip).ok()) << "rays, no capture";

  EXPECT_FALSE(renderSunShadowMap(s, mapOf(8)).ok());
  EXPECT_FALSE(renderShadowMap(s, glm::vec3(0.0f), mapOf(64)).ok());
  Scene noSun = s;
  noSun.lights.clear();
  auto r = renderSunShadowMap(noSun, mapOf(64));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.message(), "yard.gltf: shadow map: the scene has no directional light");
  EXPECT_FALSE(bakeShadowDistanceField(noSun, b.texels, nullptr, b.capture.get(), {}).ok());
  Scene empty;
  addSun(empty, {0, -1, 0});
  EXPECT_FALSE(renderSunShadowMap(empty, mapOf(64)).ok());
  Scene dynamicOnly = s;
  dynamicOnly.instances[0].dynamic = true;
  EXPECT_FALSE(renderSunShadowMap(dynamicOnly, mapOf(64)).ok()) << "dynamic objects cast no static shadow";
}

uint32_t pngWidth(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  unsigned char h[24] = {};
  f.read(reinterpret_cast<char*>(h), 24);
  return uint32_t(h[16]) << 24 | uint32_t(h[17]) << 16 | uint32_t(h[18]) << 8 | uint32_t(h[19]);
}

TEST(ShadowCases, DumpWritesTheDfPerPageAndADownscaledMap) {
  Scene s;
  addShadowGround(s, 4.0f);
  addPlate(s, -6.0f, 0.3f, 2.0f, 6.0f);
  addSun(s, {0.2f, -1.0f, 0.0f});
  ShadowBake b = prepareShadowBake(s);
  auto map = renderSunShadowMap(s, mapOf(2048));
  ASSERT_TRUE(map.ok());
  auto df = bakeShadowDistanceField(s, b.texels, &*map, b.capture.get(), {});
  ASSERT_TRUE(df.ok());
  const std::string dir = testing::TempDir() + "/shadow_dump";
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(writeShadowDfPngs(dir, *df).ok());
  EXPECT_EQ(pngWidth(dir + "/page0/shadow_df.png"), uint32_t(df->pageSize));
  ASSERT_TRUE(writeShadowMapPng(dir + "/shadowmap.png", *map, 1024).ok());
  EXPECT_EQ(pngWidth(dir + "/shadowmap.png"), 1024u);
  ASSERT_TRUE(writeShadowMapPng(dir + "/small.png", *map, 300).ok());
  EXPECT_EQ(pngWidth(dir + "/small.png"), 293u) << "2048 / ceil(2048 / 300) = 292.6 → 293";
  EXPECT_FALSE(writeShadowMapPng(dir + "/no/such/dir/shadowmap.png", *map).ok());
  std::filesystem::remove_all(dir);
}

TEST(ShadowCases, FormatRecordDescribesTheBake) {
  Scene s;
  addShadowGround(s, 2.0f);
  addSun(s, {0, -2, 0});
  auto map = renderSunShadowMap(s, mapOf(128));
  ASSERT_TRUE(map.ok());
  DistanceFieldOptions o;
  o.gridSamples = 12;
  o.squareSize = 0.75f;
  format::StaticShadow rec;
  describeStaticShadow(rec, *map, o);
  EXPECT_EQ(rec.dfGridSamples, 12u);
  EXPECT_EQ(rec.shadowMapSize, 128u);
  EXPECT_FLOAT_EQ(rec.dfSquareSize, 0.75f);
  EXPECT_FLOAT_EQ(rec.dfEdge, 0.5f);
  EXPECT_FLOAT_EQ(rec.sunDirection[1], -1.0f);
}

}  // namespace
