// A straight shadow edge from an analytic occluder: the reconstructed DF edge against the
// true one, the shadow-map resolution sweep, the ray-traced reference, determinism.
#include <gtest/gtest.h>

#include "tests/support/shadow_scenes.h"

namespace {

using namespace glim;
using namespace glim::cook;
using namespace glim::test;

constexpr float kPlateEdge = 0.37f, kPlateHeight = 2.0f;
const glm::vec3 kTiltedSun{0.2f, -1.0f, 0.15f};

Scene edgeScene(glm::vec3 sun) {
  Scene s;
  s.sourcePath = "edge.gltf";
  addShadowGround(s, 6.0f);
  addPlate(s, -8.0f, kPlateEdge, kPlateHeight, 8.0f);
  addSun(s, sun);
  return s;
}

struct Baked {
  ShadowDistanceField df;
  EdgeError error;
};

Baked bakeEdge(const Scene& s, const ShadowBake& b, int resolution, DistanceFieldOptions o = {}) {
  ShadowMapOptions mo;
  mo.resolution = resolution;
  auto map = renderSunShadowMap(s, mo);
  EXPECT_TRUE(map.ok()) << map.message();
  auto df = bakeShadowDistanceField(s, b.texels, &*map, b.capture.get(), o);
  EXPECT_TRUE(df.ok()) << df.message();
  Baked out{*df, {}};
  const float truth = analyticEdgeX(kPlateEdge, kPlateHeight, s.sun()->direction);
  out.error = measureEdge(b.texels, b.atlas.entries[0], out.df.pages[0], truth);
  return out;
}

TEST(ShadowEdge, WithinAQuarterTexelAtDefaultSettings) {
  for (glm::vec3 sun : {glm::vec3(0, -1, 0), kTiltedSun}) {
    Scene s = edgeScene(sun);
    ShadowBake b = prepareShadowBake(s);
    ASSERT_TRUE(b.capture);
    Baked r = bakeEdge(s, b, ShadowMapOptions{}.resolution);
    EXPECT_GT(r.error.rows, 30) << "the edge crosses every ground row";
    EXPECT_EQ(r.error.rowsWithout, 0);
    EXPECT_LT(r.error.maxTexels, 0.25f) << "sun (" << sun.x << ", " << sun.y << ", " << sun.z << ")";
    EXPECT_GT(r.df.stats.edgeTexels, 0u);
  }
}

TEST(ShadowEdge, ErrorShrinksWithShadowMapResolution) {
  // One edge's error depends on where it falls in its map texel, so average over edge positions.
  const std::vector<int> resolutions = {64, 256, 1024, 4096};
  std::vector<float> mean(resolutions.size(), 0.0f);
  const float offsets[] = {0.0f, 0.071f, 0.143f, 0.219f};
  for (float offset : offsets) {
    Scene s = edgeScene(kTiltedSun);
    s.meshes[1].primitives[0].positions[1].x += offset;  // the plate's edge corners
    s.meshes[1].primitives[0].positions[2].x += offset;
    ShadowBake b = prepareShadowBake(s);
    ASSERT_TRUE(b.capture);
    for (size_t r = 0; r < resolutions.size(); ++r) {
      ShadowMapOptions mo;
      mo.resolution = resolutions[r];
      auto map = renderSunShadowMap(s, mo);
      ASSERT_TRUE(map.ok());
      auto df = bakeShadowDistanceField(s, b.texels, &*map, b.capture.get(), {});
      ASSERT_TRUE(df.ok());
      const float truth = analyticEdgeX(kPlateEdge + offset, kPlateHeight, kTiltedSun);
      EdgeError e = measureEdge(b.texels, b.atlas.entries[0], df->pages[0], truth);
      EXPECT_EQ(e.rowsWithout, 0);
      mean[r] += e.meanTexels / float(std::size(offsets));
    }
  }
  for (size_t r = 0; r < resolutions.size(); ++r)
    std::printf("shadow map %5d: mean edge error %.4f texels\n", resolutions[r], mean[r]);
  EXPECT_GT(mean[0], 4.0f * mean[3]) << "a 64² map puts the edge on a 25 cm grid";
  for (size_t r = 1; r < mean.size(); ++r) EXPECT_LT(mean[r], mean[r - 1] + 0.005f) << resolutions[r];
}

TEST(ShadowEdge, GridSizesFourToSixteenStayWithinAQuarterTexel) {
  Scene s = edgeScene(kTiltedSun);
  ShadowBake b = prepareShadowBake(s);
  ASSERT_TRUE(b.capture);
  for (int grid : {4, 5, 12, 16}) {
    DistanceFieldOptions o;
    o.gridSamples = grid;
    Baked r = bakeEdge(s, b, 4096, o);
    EXPECT_EQ(r.error.rowsWithout, 0) << grid;
    EXPECT_LT(r.error.maxTexels, 0.25f) << "grid " << grid;
  }
}

TEST(ShadowEdge, WithoutBisectionTheGridAloneIsCoarser) {
  Scene s = edgeScene(kTiltedSun);
  ShadowBake b = prepareShadowBake(s);
  ASSERT_TRUE(b.capture);
  DistanceFieldOptions coarse;
  coarse.refineSteps = 0;
  coarse.gridSamples = 4;
  DistanceFieldOptions fine = coarse;
  fine.refineSteps = 4;
  Baked rc = bakeEdge(s, b, 2048, coarse), rf = bakeEdge(s, b, 2048, fine);
  EXPECT_LT(rf.error.meanTexels, rc.error.meanTexels) << "bisection is what buys the sub-grid edge";
}

TEST(ShadowEdge, RaysReferenceAgreesWithShadowMapWithinItsResolution) {
  Scene s = edgeScene(kTiltedSun);
  ShadowBake b = prepareShadowBake(s);
  ASSERT_TRUE(b.capture);
  ShadowMapOptions mo;
  mo.resolution = 1024;
  auto map = renderSunShadowMap(s, mo);
  ASSERT_TRUE(map.ok());
  DistanceFieldOptions o;
  auto viaMap = bakeShadowDistanceField(s, b.texels, &*map, b.capture.get(), o);
  o.mode = DistanceFieldOptions::Mode::Rays;
  auto viaRays = bakeShadowDistanceField(s, b.texels, nullptr, b.capture.get(), o);
  ASSERT_TRUE(viaMap.ok() && viaRays.ok()) << viaRays.message();
  EXPECT_GT(viaRays->stats.rays, viaMap->stats.rays);
  const float half = 0.5f * o.squareSize;
  // Two map texels (the edge snaps to a texel either side) plus one 8-bit step each.
  const float tolerance = 2.0f * map->texelSize + 2.0f * 2.0f * half / 255.0f;
  float worst = 0.0f;
  const TexelPage& page = b.texels.pages[0];
  for (size_t i = 0; i < page.texels.size(); ++i) {
    if (!page.texels[i].valid()) continue;
    const float dm = math::decodeShadowDistance(math::dequantiseShadowDf(viaMap->pages[0][i]), half);
    const float dr = math::decodeShadowDistance(math::dequantiseShadowDf(viaRays->pages[0][i]), half);
    worst = std::max(worst, std::fabs(dm - dr));
  }
  EXPECT_LE(worst, tolerance) << "map texel " << map->texelSize << " m";
  const float truth = analyticEdgeX(kPlateEdge, kPlateHeight, s.sun()->direction);
  EdgeError rays = measureEdge(b.texels, b.atlas.entries[0], viaRays->pages[0], truth);
  EXPECT_LT(rays.maxTexels, 0.1f) << "the reference is exact up to bisection and 8 bits";
}

TEST(ShadowEdge, OneAndTwoThreadsGiveIdenticalBytes) {
  Scene s = edgeScene(kTiltedSun);
  ShadowBake b = prepareShadowBake(s);
  ASSERT_TRUE(b.capture);
  std::vector<std::vector<uint8_t>> df[2];
  std::vector<float> depth[2];
  for (int threads : {1, 2}) {
    ShadowMapOptions mo;
    mo.resolution = 1024;
    mo.threads = threads;
    auto map = renderSunShadowMap(s, mo);
    ASSERT_TRUE(map.ok());
    DistanceFieldOptions o;
    o.threads = threads;
    auto r = bakeShadowDistanceField(s, b.texels, &*map, b.capture.get(), o);
    ASSERT_TRUE(r.ok());
    df[threads - 1] = r->pages;
    depth[threads - 1] = map->depth;
  }
  EXPECT_TRUE(depth[0] == depth[1]);
  EXPECT_TRUE(df[0] == df[1]);
}

}  // namespace
