// Radiosity passes against analytic answers: white furnace, uniform sky, leaks, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <utility>

#include "tests/support/lightmap_bake.h"
#include "tests/support/scene_builders.h"
#include "cooker/capture/embree_capture.h"
#include "cooker/radiosity/bounce_convergence.h"
#include "cooker/radiosity/radiosity.h"
#include "runtime/math/color.h"

namespace {

using namespace glim::cook;
using glim::test::addBox;
using glim::test::addGround;
using glim::test::addMaterial;
using glim::test::mergeLastTwoInstances;
constexpr double kPi = 3.14159265358979323846;

using Baked = glim::test::BakedLightmap;

Baked bake(const Scene& s, float texelsPerMeter, const RadiosityOptions& ro) {
  return glim::test::bakeLightmapOf(s, texelsPerMeter, ro);
}

// The same bake on threadsA and on threadsB threads (determinism tests).
std::pair<Baked, Baked> bakeOnThreads(const Scene& s, float texelsPerMeter, RadiosityOptions ro, int threadsA,
                                      int threadsB) {
  ro.threads = threadsA;
  Baked a = bake(s, texelsPerMeter, ro);
  ro.threads = threadsB;
  Baked b = bake(s, texelsPerMeter, ro);
  return {std::move(a), std::move(b)};
}

TEST(Radiosity, WhiteFurnace) {
  // Inside a closed box whose faces all emit Le and reflect a: incoming radiance Le/(1−a).
  for (float a : {0.5f, 0.8f}) {
    Scene s;
    const float Le = 0.7f;
    addBox(s, glm::vec3(-1), glm::vec3(1), /*inward=*/true, addMaterial(s, glm::vec3(a), glm::vec3(Le)));
    RadiosityOptions ro;
    ro.cubeResolution = 16;
    Baked b = bake(s, 4.0f, ro);
    ASSERT_GT(b.lighting.passes.size(), 3u);
    const double want = kPi * Le / (1.0 - a);
    size_t checked = 0;
    for (size_t pg = 0; pg < b.texels.pages.size(); ++pg)
      for (size_t i = 0; i < b.texels.pages[pg].texels.size(); ++i) {
        if (!b.texels.pages[pg].texels[i].valid()) continue;
        ASSERT_NEAR(b.irradiance[pg][i].g, want, 0.01 * want) << "a=" << a << " texel " << i;
        ++checked;
      }
    EXPECT_EQ(checked, b.texels.stats().valid());
    EXPECT_GT(checked, 300u);
  }
}

TEST(Radiosity, UniformSkyOverAnUnoccludedPlane) {
  Scene s;
  addGround(s, 200.0f, addMaterial(s, glm::vec3(0.5f)));
  s.sky.type = SkyType::Constant;
  s.sky.radiance = glm::vec3(1.3f);
  RadiosityOptions ro;
  ro.cubeResolution = 32;
  Baked b = bake(s, 0.05f, ro);  // 20 × 20 texels
  ASSERT_GE(b.lighting.passes.size(), 1u);
  double want = kPi * 1.3;
  size_t n = 0;
  for (size_t i = 0; i < b.irradiance[0].size(); ++i) {
    if (!b.texels.pages[0].texels[i].valid()) continue;
    EXPECT_NEAR(b.irradiance[0][i].r, want, 0.005 * want);
    ++n;
  }
  EXPECT_GT(n, 300u);
  // Nothing above the plane to bounce from: pass 2 adds nothing, auto stops there.
  EXPECT_EQ(b.lighting.passes.size(), 2u);
  EXPECT_EQ(b.lighting.passes[1].energy, 0.0);
}

// A walled room: outer faces outward, inner faces inward, wall thickness t.
void addRoom(Scene& s, glm::vec3 lo, glm::vec3 hi, float t, int material) {
  addBox(s, lo, hi, /*inward=*/false, material);
  addBox(s, lo + glm::vec3(t), hi - glm::vec3(t), /*inward=*/true, material);
}

TEST(Radiosity, ClosedRoomBesideASunlitExteriorStaysDark) {
  Scene s;
  int grey = addMaterial(s, glm::vec3(0.6f));
  addGround(s, 8.0f, grey);
  addRoom(s, {-2, 0.01f, -2}, {2, 3, 2}, 0.2f, grey);
  s.sky.type = SkyType::Constant;
  s.sky.radiance = glm::vec3(1.0f);
  PunctualLight sun;
  sun.type = PunctualType::Directional;
  sun.direction = glm::normalize(glm::vec3(0.3f, -1.0f, 0.2f));
  sun.intensity = 5.0f;
  s.lights.push_back(sun);
  RadiosityOptions ro;
  ro.cubeResolution = 16;
  ro.bounces = 3;
  Baked b = bake(s, 2.0f, ro);
  double inside = 0.0, outside = 0.0;
  for (size_t pg = 0; pg < b.texels.pages.size(); ++pg)
    for (size_t i = 0; i < b.texels.pages[pg].texels.size(); ++i) {
      const LightmapTexel& t = b.texels.pages[pg].texels[i];
      if (!t.valid()) continue;
      double e = glim::math::luma(b.irradiance[pg][i]);
      if (t.instance == 2) inside = std::max(inside, e);       // the room's inner faces
      if (t.instance == 0) outside = std::max(outside, e);     // the ground
    }
  EXPECT_GT(outside, 3.0);
  // Rays cannot cross closed geometry, so any light inside is a leak through texel
  // placement or lookups; one part in 10^4 of the exterior would already show in 8 bits.
  EXPECT_LT(inside, 1e-4 * outside);
}

TEST(Radiosity, ATexelThickWallBetweenALitAndAnUnlitRoomDoesNotLeak) {
  Scene s;
  const float texel = 0.25f;  // 4 texels per metre
  int grey = addMaterial(s, glm::vec3(0.6f));
  int lamp = addMaterial(s, glm::vec3(0.6f), glm::vec3(10.0f));
  // Lit room [-3, 0) and unlit room (0, 3] in x, sharing a wall of one texel's thickness.
  addBox(s, {-3, 0, -1}, {-texel / 2, 2, 1}, /*inward=*/true, lamp);
  addBox(s, {texel / 2, 0, -1}, {3, 2, 1}, /*inward=*/true, grey);
  RadiosityOptions ro;
  ro.cubeResolution = 16;
  ro.bounces = 2;
  Baked b = bake(s, 1.0f / texel, ro);
  double lit = 0.0, dark = 0.0;
  for (size_t pg = 0; pg < b.texels.pages.size(); ++pg)
    for (size_t i = 0; i < b.texels.pages[pg].texels.size(); ++i) {
      const LightmapTexel& t = b.texels.pages[pg].texels[i];
      if (!t.valid()) continue;
      double e = glim::math::luma(b.irradiance[pg][i]);
      (t.instance == 0 ? lit : dark) = std::max(t.instance == 0 ? lit : dark, e);
    }
  EXPECT_GT(lit, 10.0);
  EXPECT_EQ(dark, 0.0);
}

TEST(Radiosity, BitIdenticalWhateverTheThreadCount) {
  Scene s;
  int grey = addMaterial(s, glm::vec3(0.6f, 0.5f, 0.4f));
  addGround(s, 10.0f, grey);
  addBox(s, {-1, 0, -1}, {1, 2, 1}, false, grey);
  s.sky.type = SkyType::Gradient;
  s.sky.zenith = {0.3f, 0.5f, 1.0f};
  s.sky.horizon = {0.8f, 0.8f, 0.9f};
  s.sky.ground = {0.2f, 0.2f, 0.2f};
  RadiosityOptions ro;
  ro.cubeResolution = 8;
  ro.bounces = 2;
  ro.jitter = true;
  auto [a, c] = bakeOnThreads(s, 2.0f, ro, 1, 2);
  ASSERT_EQ(a.lighting.sh.size(), c.lighting.sh.size());
  for (size_t pg = 0; pg < a.lighting.sh.size(); ++pg)
    EXPECT_EQ(std::memcmp(a.lighting.sh[pg].data(), c.lighting.sh[pg].data(), a.lighting.sh[pg].size() * sizeof(a.lighting.sh[pg][0])), 0);
}

TEST(Radiosity, SkipsWhatTheSceneDoesNotCallFor) {
  Scene s;
  addGround(s, 5.0f, addMaterial(s, glm::vec3(0.5f)));
  RadiosityOptions ro;
  ro.cubeResolution = 4;
  Baked dark = bake(s, 1.0f, ro);
  EXPECT_TRUE(dark.lighting.passes.empty());
  ASSERT_EQ(dark.lighting.notes.size(), 2u);
  EXPECT_NE(dark.lighting.notes[0].find("pass 1: skipped"), std::string::npos);

  PunctualLight sun;
  sun.type = PunctualType::Directional;
  sun.direction = {0, -1, 0};
  s.lights.push_back(sun);
  Baked sunOnly = bake(s, 1.0f, ro);
  ASSERT_FALSE(sunOnly.lighting.passes.empty());
  EXPECT_EQ(sunOnly.lighting.passes[0].pass, 2) << "no emitters: the first pass run is the sun's bounce";
}

TEST(Radiosity, PointLightDirectTermIsInTheLightmap) {
  Scene s;
  addGround(s, 5.0f, addMaterial(s, glm::vec3(0.0f)));
  PunctualLight p;
  p.type = PunctualType::Point;
  p.position = {0, 2, 0};
  p.intensity = 8.0f;
  s.lights.push_back(p);
  RadiosityOptions ro;
  ro.cubeResolution = 4;
  Baked b = bake(s, 2.0f, ro);
  // The texel under the light: E = I/d² = 2, stored as a delta from straight above:
  // L0 = Y0·E; SH L1 then reconstructs 0.75·E along the normal (the order-1 loss).
  const TexelPage& page = b.texels.pages[0];
  float bestD = 1e9f;
  size_t best = 0;
  for (size_t i = 0; i < page.texels.size(); ++i)
    if (page.texels[i].valid() && glm::length(page.texels[i].position) < bestD) {
      bestD = glm::length(page.texels[i].position);
      best = i;
    }
  float d2 = 4.0f + bestD * bestD;
  float cosT = 2.0f / std::sqrt(d2);
  EXPECT_NEAR(b.lighting.sh[0][best].c[0].r, glim::math::kShY0 * 8.0 / d2, 1e-3);
  EXPECT_NEAR(b.irradiance[0][best].r, 0.25f * 8.0f / d2 + 0.5f * 8.0f / d2 * cosT, 1e-2);
}

bool sameSh(const LightmapLighting& a, const LightmapLighting& b) {
  if (a.sh.size() != b.sh.size()) return false;
  for (size_t pg = 0; pg < a.sh.size(); ++pg)
    if (a.sh[pg].size() != b.sh[pg].size() ||
        std::memcmp(a.sh[pg].data(), b.sh[pg].data(), a.sh[pg].size() * sizeof(a.sh[pg][0])) != 0)
      return false;
  return true;
}

Scene skyAndBoxScene() {
  Scene s;
  int grey = addMaterial(s, glm::vec3(0.6f, 0.5f, 0.4f));
  addGround(s, 10.0f, grey);
  addBox(s, {-1, 0, -1}, {1, 2, 1}, false, grey);
  s.sky.type = SkyType::Gradient;
  s.sky.zenith = {0.3f, 0.5f, 1.0f};
  s.sky.horizon = {0.8f, 0.8f, 0.9f};
  s.sky.ground = {0.2f, 0.2f, 0.2f};
  return s;
}

TEST(Radiosity, InterpolationThresholdZeroCapturesEveryTexelBitForBit) {
  Scene s = skyAndBoxScene();
  for (CaptureSampler sampler : {CaptureSampler::Cube, CaptureSampler::Hemisphere}) {
    RadiosityOptions ro;
    ro.cubeResolution = 6;
    ro.bounces = 1;
    ro.jitter = true;
    ro.sampler = sampler;
    Baked full = bake(s, 4.0f, ro);
    ro.interpolationPasses = 2;
    ro.interpolationThreshold = 0.0f;
    Baked levels = bake(s, 4.0f, ro);  // the level-by-level path, every texel captured
    EXPECT_TRUE(sameSh(full.lighting, levels.lighting));
    for (const PassReport& p : levels.lighting.passes) {
      EXPECT_EQ(p.interpolated, 0u);
      EXPECT_EQ(p.captured, full.lighting.passes[size_t(p.pass - 1)].captured);
    }
  }
}

TEST(Radiosity, InterpolationUnderAUniformSkyReproducesTheFullCapture) {
  Scene s;
  addGround(s, 200.0f, addMaterial(s, glm::vec3(0.5f)));
  addBox(s, {-20, 0, -20}, {-10, 30, 10}, false, addMaterial(s, glm::vec3(0.5f)));  // a tower: a gradient on the ground
  s.sky.type = SkyType::Constant;
  s.sky.radiance = glm::vec3(1.3f);
  RadiosityOptions ro;
  ro.cubeResolution = 16;
  ro.bounces = 0;
  ro.sampler = CaptureSampler::Hemisphere;
  Baked full = bake(s, 0.3f, ro);
  ro.interpolationPasses = 2;
  ro.interpolationThreshold = 0.02f;
  Baked interp = bake(s, 0.3f, ro);
  const PassReport& p = interp.lighting.passes.front();
  EXPECT_GT(p.interpolated, full.lighting.passes.front().captured / 2) << "most of an open plane is smooth";
  EXPECT_LT(p.rays, full.lighting.rays / 2);
  double worst = 0.0;
  for (size_t i = 0; i < full.irradiance[0].size(); ++i) {
    if (!full.texels.pages[0].texels[i].valid()) continue;
    worst = std::max(worst, double(std::abs(interp.irradiance[0][i].r - full.irradiance[0][i].r)));
  }
  EXPECT_LT(worst, 0.03 * kPi * 1.3) << "interpolated texels stay within the threshold's reach of a capture";
}

// A floating box under a sky that is bright above and black below: each face is one chart
// of constant light, neighbouring charts differ by up to everything, and the gutters
// between charts are narrower than the coarse grid.
Scene floatingBoxUnderHalfSky() {
  Scene s;
  addBox(s, {-1, 4, -1}, {1, 6, 1}, false, addMaterial(s, glm::vec3(0.5f)));
  s.sky.type = SkyType::Gradient;
  s.sky.zenith = glm::vec3(1.0f);
  s.sky.horizon = glm::vec3(0.3f);
  s.sky.ground = glm::vec3(0.0f);
  return s;
}

// Every valid texel of `interpolated` equals the full capture's (each face is constant, so an
// interpolated texel that mixed two faces would differ).
void expectMatchesFullCapture(const Baked& interpolated, const Baked& full) {
  size_t checked = 0;
  for (size_t i = 0; i < full.irradiance[0].size(); ++i) {
    if (!full.texels.pages[0].texels[i].valid()) continue;
    ASSERT_NEAR(interpolated.irradiance[0][i].r, full.irradiance[0][i].r, 1e-4 * (1.0 + full.irradiance[0][i].r))
        << "texel " << i;
    ++checked;
  }
  EXPECT_GT(checked, 1000u);
}

TEST(Radiosity, InterpolationNeverCrossesAChartBorder) {
  // floatingBoxUnderHalfSky: with a threshold that accepts any difference, only the chart
  // checks keep interpolation from mixing two faces.
  Scene s = floatingBoxUnderHalfSky();
  RadiosityOptions ro;
  ro.cubeResolution = 8;
  ro.bounces = 0;
  Baked full = bake(s, 24.0f, ro);
  ro.interpolationPasses = 3;
  ro.interpolationThreshold = 10.0f;
  Baked interp = bake(s, 24.0f, ro);
  EXPECT_GT(interp.lighting.passes.front().interpolated, full.lighting.passes.front().captured / 2);
  expectMatchesFullCapture(interp, full);
}

TEST(Radiosity, InterpolatedBakeIsBitIdenticalWhateverTheThreadCount) {
  Scene s = skyAndBoxScene();
  RadiosityOptions ro;
  ro.cubeResolution = 8;
  ro.bounces = 2;
  ro.sampler = CaptureSampler::Hemisphere;
  ro.interpolationPasses = 2;
  ro.interpolationThreshold = 0.05f;
  auto [a, c] = bakeOnThreads(s, 4.0f, ro, 1, 2);
  EXPECT_TRUE(sameSh(a.lighting, c.lighting));
  EXPECT_GT(a.lighting.passes.front().interpolated, 0u);
}

TEST(Radiosity, OneSidedInterpolationNeverCrossesAChartBorderAndCapturesFewerEdges) {
  // The floating box of InterpolationNeverCrossesAChartBorder: with the pairs along chart
  // edges allowed, more texels are interpolated, still never from another face.
  Scene s = floatingBoxUnderHalfSky();
  RadiosityOptions ro;
  ro.cubeResolution = 8;
  ro.bounces = 0;
  Baked full = bake(s, 24.0f, ro);
  ro.interpolationPasses = 3;
  ro.interpolationThreshold = 10.0f;
  Baked both = bake(s, 24.0f, ro);
  ro.oneSidedInterpolation = true;
  Baked oneSided = bake(s, 24.0f, ro);
  const PassReport& pb = both.lighting.passes.front();
  const PassReport& po = oneSided.lighting.passes.front();
  EXPECT_GT(po.interpolated, pb.interpolated);
  EXPECT_LT(po.refinedAtEdges, pb.refinedAtEdges);
  EXPECT_LT(po.rays, pb.rays);
  expectMatchesFullCapture(oneSided, full);
}

TEST(Radiosity, ALargeBakeIsBitIdenticalForOneAndThreeThreads) {
  // Enough texels that the interpolation decisions, the material gather and the dilation
  // really split over threads (chunks of at least 4,096 texels, bands of at least 64 rows).
  Scene s = skyAndBoxScene();
  RadiosityOptions ro;
  ro.cubeResolution = 4;
  ro.bounces = 1;
  ro.sampler = CaptureSampler::Hemisphere;
  ro.interpolationPasses = 3;
  ro.interpolationThreshold = 0.05f;
  ro.oneSidedInterpolation = true;
  auto [a, c] = bakeOnThreads(s, 24.0f, ro, 1, 3);
  ASSERT_GE(a.lighting.pageSize, 3 * 64);
  size_t valid = 0;
  for (const auto& page : a.lighting.captured)
    for (uint8_t v : page) valid += v;
  EXPECT_GT(a.lighting.passes.front().captured + a.lighting.passes.front().interpolated, size_t(3 * 4096));
  EXPECT_GT(valid, 0u);
  EXPECT_TRUE(sameSh(a.lighting, c.lighting));
  EXPECT_EQ(a.lighting.captured, c.lighting.captured);
}

TEST(Radiosity, AdaptiveRaysAndOneSidedInterpolationAreBitIdenticalWhateverTheThreadCount) {
  Scene s = skyAndBoxScene();
  RadiosityOptions ro;
  ro.cubeResolution = 8;
  ro.bounces = 2;
  ro.sampler = CaptureSampler::Hemisphere;
  ro.interpolationPasses = 2;
  ro.interpolationThreshold = 0.05f;
  ro.oneSidedInterpolation = true;
  ro.adaptiveRays = true;
  ro.adaptiveTolerance = 0.05f;
  auto [a, c] = bakeOnThreads(s, 4.0f, ro, 1, 2);
  EXPECT_TRUE(sameSh(a.lighting, c.lighting));
  EXPECT_GT(a.lighting.passes.front().interpolated, 0u);
  size_t early = 0;
  for (const PassReport& p : a.lighting.passes) early += p.earlyStops;
  EXPECT_GT(early, 0u);
  for (size_t k = 0; k < a.lighting.passes.size(); ++k)
    EXPECT_EQ(a.lighting.passes[k].earlyStops, c.lighting.passes[k].earlyStops);
}

TEST(Radiosity, AdaptiveRaysUnderAUniformSkyKeepTheOpenGroundAtPiL) {
  // An open plane under a uniform sky: every first batch is all sky, stops, and gives E = πL.
  Scene s;
  addGround(s, 200.0f, addMaterial(s, glm::vec3(0.5f)));
  s.sky.type = SkyType::Constant;
  s.sky.radiance = glm::vec3(1.3f);
  RadiosityOptions ro;
  ro.cubeResolution = 8;
  ro.bounces = 0;
  ro.sampler = CaptureSampler::Hemisphere;
  ro.adaptiveRays = true;
  Baked b = bake(s, 0.1f, ro);
  const PassReport& p = b.lighting.passes.front();
  EXPECT_EQ(p.earlyStops, p.captured);
  size_t checked = 0;
  for (size_t i = 0; i < b.irradiance[0].size(); ++i) {
    if (!b.texels.pages[0].texels[i].valid()) continue;
    ASSERT_NEAR(b.irradiance[0][i].r, kPi * 1.3, 1e-4 * kPi * 1.3) << "texel " << i;
    ++checked;
  }
  EXPECT_GT(checked, 100u);
}

// ---- Convergence of the bounces (bounce_convergence.h) ----

TEST(BounceTail, AGeometricSeriesGetsItsExactTail) {
  const std::vector<double> series = {5.0, 4.5, 4.05, 3.645, 3.2805};
  const TailEstimate t = estimateTail(series);
  ASSERT_TRUE(t.extrapolate) << t.why;
  EXPECT_NEAR(t.ratio, 0.9, 1e-12);
  EXPECT_NEAR(t.tailFactor * series.back(), 3.2805 * 9.0, 1e-9);
  // With the ratio constant the bound allows for kRatioFloor only: ~1 % of the last increment.
  EXPECT_GT(t.boundFactor, 0.0);
  EXPECT_LT(t.boundFactor, 0.011);
}

TEST(BounceTail, NoTailWhereTheIncrementsDoNotDecayGeometrically) {
  // Too short, a dark bounce, growing increments, a rising ratio (two parts decaying at 0.9
  // and 0.4), a ratio that jumps about, a ratio whose changes do not shrink.
  EXPECT_FALSE(estimateTail({1.0, 0.9, 0.81}).extrapolate);
  EXPECT_FALSE(estimateTail({1.0, 0.0, 0.5, 0.25}).extrapolate);
  EXPECT_FALSE(estimateTail({1.0, 1.2, 1.3, 1.35}).extrapolate);
  std::vector<double> mixture;
  for (int k = 1; k <= 6; ++k) mixture.push_back(std::pow(0.9, k) + std::pow(0.4, k));
  EXPECT_STREQ(estimateTail(mixture).why, "the ratio is rising");
  EXPECT_STREQ(estimateTail({1.0, 0.5, 0.4, 0.1}).why, "the ratio is unstable");
  // Ratios 0.9, 0.87, 0.84: a change of 0.03 after one of 0.03.
  EXPECT_STREQ(estimateTail({1.0, 0.9, 0.783, 0.65772}).why, "the ratio is not settling");
  EXPECT_STREQ(estimateTail({1.0, 0.9999, 0.9998, 0.9997}).why, "the ratio is too close to 1");
}

TEST(BounceTail, TheBoundCoversARatioThatSettlesGeometrically) {
  // Ratios approaching 0.8 from above, their changes halving: Δ_k+1 = Δ_k (0.8 + 0.1·2^−k).
  std::vector<double> series = {1.0};
  for (int k = 1; k < 60; ++k) series.push_back(series.back() * (0.8 + 0.1 * std::pow(0.5, k)));
  for (size_t n = 6; n < 12; ++n) {
    std::vector<double> head(series.begin(), series.begin() + long(n));
    const TailEstimate t = estimateTail(head);
    ASSERT_TRUE(t.extrapolate) << n << ": " << t.why;
    double truth = 0.0;
    for (size_t k = n; k < series.size(); ++k) truth += series[k];
    EXPECT_LE(std::abs(t.tailFactor * head.back() - truth), t.boundFactor * head.back()) << n;
    EXPECT_GE(t.tailFactor * head.back(), truth) << "ratios from above: the tail errs high, within the bound";
  }
}

TEST(BounceTail, ARisingRatioUnderTheScenesCeilingGetsATailThatNeverOvershoots) {
  // Two parts decaying at 0.9 and 0.7: the ratio rises toward 0.9 from below for many passes.
  // With a ceiling of 0.9 (another series of the scene settled there) the tail is the last
  // ratio's — low, never above the truth — and the bound covers the truth.
  std::vector<double> series;
  for (int k = 1; k <= 200; ++k) series.push_back(std::pow(0.9, k) + std::pow(0.7, k));
  const double ceiling = 0.9 + 1e-4;
  for (size_t n = 6; n <= 16; ++n) {
    std::vector<double> head(series.begin(), series.begin() + long(n));
    EXPECT_STREQ(estimateTail(head).why, "the ratio is rising") << n;
    const TailEstimate t = estimateTail(head, ceiling);
    ASSERT_TRUE(t.extrapolate) << n << ": " << t.why;
    EXPECT_TRUE(t.underCeiling);
    EXPECT_DOUBLE_EQ(t.ratioHigh, ceiling);
    double truth = 0.0;
    for (size_t k = n; k < series.size(); ++k) truth += series[k];
    EXPECT_LE(t.tailFactor * head.back(), truth) << n << ": a rising ratio's tail errs low";
    EXPECT_LE(truth - t.tailFactor * head.back(), t.boundFactor * head.back()) << n;
  }
  // A ceiling that says nothing about this series: far above its ratio, below it, or at 1.
  std::vector<double> head(series.begin(), series.begin() + 6);
  EXPECT_STREQ(estimateTail(head, 0.97).why, "the ratio is rising");
  EXPECT_STREQ(estimateTail(head, 0.85).why, "the ratio is rising") << "more than the noise below its ratio";
  EXPECT_STREQ(estimateTail(head, 1.0).why, "the ratio is rising");
  // A settled series ignores the ceiling and tells the scene how high its ratio may go.
  const TailEstimate settled = estimateTail({5.0, 4.5, 4.05, 3.645, 3.2805}, 0.95);
  ASSERT_TRUE(settled.extrapolate);
  EXPECT_FALSE(settled.underCeiling);
  EXPECT_GT(settled.ratioHigh, 0.9);
  EXPECT_LT(settled.ratioHigh, 0.9 + 2e-4);
}

TEST(BounceTail, TheScenesSettledSeriesSetTheCeilingForTheRisingOnes) {
  // Per channel, one series per instance: one settled at 0.9, one rising toward it (a corner
  // instance fed by the others), one rising far below it (another room), one whose light does
  // not shrink. Only the second gets a tail under the ceiling.
  std::vector<std::vector<double>> series(4);
  for (int k = 1; k <= 8; ++k) {
    series[0].push_back(5.0 * std::pow(0.9, k));
    series[1].push_back(std::pow(0.9, k) + std::pow(0.7, k));
    series[2].push_back(std::pow(0.5, k) + std::pow(0.3, k));
    series[3].push_back(1.0 + 0.1 * k);
  }
  const std::vector<TailEstimate> t = estimateSceneTails(series);
  ASSERT_EQ(t.size(), 4u);
  ASSERT_TRUE(t[0].extrapolate);
  EXPECT_FALSE(t[0].underCeiling);
  ASSERT_TRUE(t[1].extrapolate) << t[1].why;
  EXPECT_TRUE(t[1].underCeiling);
  EXPECT_DOUBLE_EQ(t[1].ratioHigh, t[0].ratioHigh);
  EXPECT_FALSE(t[2].extrapolate);
  EXPECT_STREQ(t[2].why, "the ratio is rising");
  EXPECT_FALSE(t[3].extrapolate);
  // Without a settled series there is no ceiling: the rising one keeps the plain series.
  const std::vector<TailEstimate> alone = estimateSceneTails({series[1], series[2]});
  EXPECT_FALSE(alone[0].extrapolate);
  EXPECT_FALSE(alone[1].extrapolate);
}

TEST(BounceTail, LaterPassesTraceFewerRaysWithAFloor) {
  EXPECT_EQ(laterPassShare(1.0, 0.1, 1.0), 1.0) << "1 = every pass as the first";
  EXPECT_DOUBLE_EQ(laterPassShare(0.25, 0.8, 1.0), 0.2);
  EXPECT_DOUBLE_EQ(laterPassShare(0.25, 1e-6, 1.0), 1.0 / 16.0);
  EXPECT_EQ(laterPassResolution(32, 1.0), 32);
  EXPECT_EQ(laterPassResolution(32, 0.25), 16);
  EXPECT_EQ(laterPassResolution(32, 1.0 / 64.0), 8) << "at least a quarter of the rows";
  EXPECT_EQ(laterPassResolution(8, 0.01), 4);
  EXPECT_EQ(laterPassResolution(3, 0.01), 3);
}

// The closed white furnace at albedo 0.9: every texel's E = π·Le/(1−a).
Scene whiteFurnace(float albedo, float Le) {
  Scene s;
  addBox(s, glm::vec3(-1), glm::vec3(1), /*inward=*/true, addMaterial(s, glm::vec3(albedo), glm::vec3(Le)));
  return s;
}

RadiosityOptions convergingOptions() {
  RadiosityOptions ro;
  ro.sampler = CaptureSampler::Hemisphere;
  ro.cubeResolution = 12;
  ro.bounceExtrapolation = true;
  ro.laterPassRays = 0.25;
  return ro;
}

uint64_t raysOfPass(const LightmapLighting& l, int pass) {
  for (const PassReport& p : l.passes)
    if (p.pass == pass) return p.rays;
  return 0;
}

TEST(Radiosity, WhiteFurnaceAtAlbedo09ConvergesWithinOnePercentInSixFirstPasses) {
  const float a = 0.9f, Le = 0.7f;
  Scene s = whiteFurnace(a, Le);
  Baked b = bake(s, 4.0f, convergingOptions());
  const double want = kPi * Le / (1.0 - a);
  size_t checked = 0;
  for (size_t pg = 0; pg < b.texels.pages.size(); ++pg)
    for (size_t i = 0; i < b.texels.pages[pg].texels.size(); ++i) {
      if (!b.texels.pages[pg].texels[i].valid()) continue;
      ASSERT_NEAR(b.irradiance[pg][i].g, want, 0.01 * want) << "texel " << i;
      ++checked;
    }
  EXPECT_GT(checked, 300u);
  const double firstPasses = double(b.lighting.rays) / double(raysOfPass(b.lighting, 1));
  EXPECT_LE(firstPasses, 6.0);
  std::printf("white furnace, albedo 0.9: %zu passes, %.2f first-pass equivalents of rays\n", b.lighting.passes.size(),
              firstPasses);
  EXPECT_EQ(b.lighting.tail.extrapolated, b.lighting.tail.series);
  EXPECT_LT(b.lighting.tail.bound, 1e-3 * b.lighting.tail.total);
  EXPECT_LT(raysOfPass(b.lighting, 3), raysOfPass(b.lighting, 1) / 2) << "later passes trace fewer rays";
  // The plain series at the same ε needs about 45 passes and ends 0.9 % low.
  RadiosityOptions plain;
  plain.sampler = CaptureSampler::Hemisphere;
  plain.cubeResolution = 12;
  Baked p = bake(s, 4.0f, plain);
  EXPECT_GT(double(p.lighting.rays) / double(raysOfPass(p.lighting, 1)), 30.0);
}

// One instance of two closed boxes apart, every wall emitting Le, albedo 0.9 and kDimAlbedo:
// its increments are 0.9^k + kDimAlbedo^k.
constexpr float kTwoRateLe = 0.7f, kDimAlbedo = 0.7f;
void addTwoRateInstance(Scene& s) {
  addBox(s, glm::vec3(-1), glm::vec3(1), /*inward=*/true, addMaterial(s, glm::vec3(0.9f), glm::vec3(kTwoRateLe)));
  addBox(s, glm::vec3(4, -1, -1), glm::vec3(6, 1, 1), /*inward=*/true,
         addMaterial(s, glm::vec3(kDimAlbedo), glm::vec3(kTwoRateLe)));
  mergeLastTwoInstances(s);
}

// Bakes s with the converging options and as the plain series run to convergence (150 passes
// of equal rays, the same first pass), asserts every valid texel within 1 % of the plain
// series and returns the worst overshoot; `each` sees every texel's plain value.
double worstOvershootOfTheTail(const Scene& s, Baked& tail, size_t& checked,
                               const std::function<void(double)>& each = {}) {
  tail = bake(s, 4.0f, convergingOptions());
  RadiosityOptions plain = convergingOptions();
  plain.bounceExtrapolation = false;
  plain.laterPassRays = 1.0;
  plain.bounces = 150;
  Baked ref = bake(s, 4.0f, plain);
  checked = 0;
  double worstOver = 0.0;
  for (size_t pg = 0; pg < ref.texels.pages.size(); ++pg)
    for (size_t i = 0; i < ref.texels.pages[pg].texels.size(); ++i) {
      if (!ref.texels.pages[pg].texels[i].valid()) continue;
      const double want = ref.irradiance[pg][i].g, got = tail.irradiance[pg][i].g;
      EXPECT_NEAR(got, want, 0.01 * want) << "texel " << i;
      if (std::abs(got - want) > 0.01 * want) return worstOver;
      worstOver = std::max(worstOver, got / want - 1.0);
      ++checked;
      if (each) each(want);
    }
  return worstOver;
}

TEST(Radiosity, TheTailNeverOvershootsWhereTheIncrementsDoNotDecayGeometrically) {
  // The two-rate instance alone: a ratio that rises for many passes and settles slowly (its
  // changes shrink by 0.7/0.9 per pass). The result must stay within 1 % of the plain series
  // run to convergence, texel by texel.
  Scene s;
  addTwoRateInstance(s);
  ASSERT_EQ(s.instances.size(), 1u);
  Baked tail;
  size_t checked = 0, dim = 0;
  const double worstOver = worstOvershootOfTheTail(s, tail, checked, [&](double want) {
    dim += want < 0.5 * kPi * kTwoRateLe / (1.0 - 0.9);
  });
  EXPECT_GT(dim, 300u) << "the dim box is there";
  EXPECT_GT(checked, 2 * dim - 10);
  RecordProperty("worst_overshoot_percent", std::to_string(100.0 * worstOver));
  std::printf("worst overshoot over the plain series: %.3f %%, %zu passes, %s\n", 100.0 * worstOver,
              tail.lighting.passes.size(), tail.lighting.notes.empty() ? "" : tail.lighting.notes.back().c_str());
}

TEST(Radiosity, AnInstanceRisingUnderABrighterOnesCeilingNeverOvershoots) {
  // The two-rate instance (a ratio rising toward 0.9 for many passes) beside a separate box of
  // albedo 0.9 whose own ratio settles at 0.9 early: that box's ratio is the ceiling under
  // which the rising instance's series may take a tail (estimateSceneTails) — the case that
  // tempts it most, since the dim box's points decay at 0.7, not at the instance's ratio (the
  // bound's deviation term must keep the bake going). Every texel must stay within 1 % of the
  // plain series run to convergence.
  Scene s;
  addTwoRateInstance(s);
  addBox(s, glm::vec3(-1, 4, -1), glm::vec3(1, 6, 1), /*inward=*/true,
         addMaterial(s, glm::vec3(0.9f), glm::vec3(kTwoRateLe)));
  ASSERT_EQ(s.instances.size(), 2u);
  Baked tail;
  size_t checked = 0;
  const double worstOver = worstOvershootOfTheTail(s, tail, checked);
  EXPECT_EQ(tail.lighting.tail.extrapolated, tail.lighting.tail.series);
  EXPECT_GT(checked, 900u);
  std::printf("worst overshoot over the plain series: %.3f %%, %zu passes, %s\n", 100.0 * worstOver,
              tail.lighting.passes.size(), tail.lighting.notes.empty() ? "" : tail.lighting.notes.back().c_str());
}

TEST(Radiosity, ConvergingBounceBakeIsBitIdenticalWhateverTheThreadCount) {
  Scene s = skyAndBoxScene();
  RadiosityOptions ro = convergingOptions();
  ro.interpolationPasses = 2;
  ro.interpolationThreshold = 0.05f;
  auto [a, c] = bakeOnThreads(s, 4.0f, ro, 1, 2);
  EXPECT_TRUE(sameSh(a.lighting, c.lighting));
  ASSERT_EQ(a.lighting.passes.size(), c.lighting.passes.size());
  for (size_t k = 0; k < a.lighting.passes.size(); ++k) EXPECT_EQ(a.lighting.passes[k].rays, c.lighting.passes[k].rays);
  EXPECT_GT(a.lighting.tail.series, 0u);
}

TEST(Radiosity, ConvergenceOptionsOffAreThePlainSeriesBitForBit) {
  // Off (the struct's defaults) against explicitly off, and against a bake where only the
  // convergence code runs with neutral values: same passes, same bytes.
  Scene s = skyAndBoxScene();
  RadiosityOptions ro;
  ro.sampler = CaptureSampler::Hemisphere;
  ro.cubeResolution = 8;
  Baked plain = bake(s, 4.0f, ro);
  ro.bounceExtrapolation = false;
  ro.laterPassRays = 1.0;
  Baked off = bake(s, 4.0f, ro);
  EXPECT_TRUE(sameSh(plain.lighting, off.lighting));
  ASSERT_EQ(plain.lighting.passes.size(), off.lighting.passes.size());
  EXPECT_EQ(plain.lighting.rays, off.lighting.rays);
  EXPECT_EQ(plain.lighting.tail.series, 0u);
  ro.laterPassRays = 0.5;
  Baked fewer = bake(s, 4.0f, ro);
  EXPECT_LT(fewer.lighting.rays, plain.lighting.rays);
  EXPECT_EQ(fewer.lighting.passes.front().rays, plain.lighting.passes.front().rays) << "pass 1 keeps its rays";
}

}  // namespace

// The linear interpolation test (RadiosityOptions::linearInterpolationTest): the same chart
// checks, the outer neighbours under them too.
TEST(Radiosity, LinearInterpolationTestNeverCrossesAChartBorder) {
  Scene s = floatingBoxUnderHalfSky();
  RadiosityOptions ro;
  ro.cubeResolution = 8;
  ro.bounces = 0;
  Baked full = bake(s, 24.0f, ro);
  ro.interpolationPasses = 3;
  ro.interpolationThreshold = 10.0f;
  ro.oneSidedInterpolation = true;
  ro.linearInterpolationTest = true;
  Baked linear = bake(s, 24.0f, ro);
  EXPECT_GT(linear.lighting.passes.front().interpolated, full.lighting.passes.front().captured / 2);
  expectMatchesFullCapture(linear, full);
}

TEST(Radiosity, LinearInterpolationTestTakesTheTowersGradientAndStaysNearTheFullCapture) {
  // The tower's shadow is a gradient on the ground: the spread test captures where it is
  // steeper than the threshold, the linear test interpolates it, and stays as close. (With
  // few rays the residuals' noise reaches threshold/2 and the linear test captures more:
  // at cube 16 and threshold 0.02 it interpolates 11,087 texels against the spread's 12,013.)
  Scene s;
  addGround(s, 200.0f, addMaterial(s, glm::vec3(0.5f)));
  addBox(s, {-20, 0, -20}, {-10, 30, 10}, false, addMaterial(s, glm::vec3(0.5f)));
  s.sky.type = SkyType::Constant;
  s.sky.radiance = glm::vec3(1.3f);
  RadiosityOptions ro;
  ro.cubeResolution = 32;
  ro.bounces = 0;
  ro.sampler = CaptureSampler::Hemisphere;
  Baked full = bake(s, 0.3f, ro);
  ro.interpolationPasses = 2;
  ro.interpolationThreshold = 0.05f;
  Baked spread = bake(s, 0.3f, ro);
  ro.linearInterpolationTest = true;
  Baked linear = bake(s, 0.3f, ro);
  EXPECT_GT(linear.lighting.passes.front().interpolated, spread.lighting.passes.front().interpolated);
  EXPECT_LT(linear.lighting.rays, spread.lighting.rays);
  double worst = 0.0;
  for (size_t i = 0; i < full.irradiance[0].size(); ++i) {
    if (!full.texels.pages[0].texels[i].valid()) continue;
    worst = std::max(worst, double(std::abs(linear.irradiance[0][i].r - full.irradiance[0][i].r)));
  }
  EXPECT_LT(worst, 0.05 * kPi * 1.3) << "interpolated texels stay within the threshold's reach of a capture";
}

TEST(Radiosity, LinearInterpolationTestIsBitIdenticalForOneTwoAndThreeThreads) {
  Scene s = skyAndBoxScene();
  RadiosityOptions ro;
  ro.cubeResolution = 4;
  ro.bounces = 1;
  ro.sampler = CaptureSampler::Hemisphere;
  ro.interpolationPasses = 3;
  ro.interpolationThreshold = 0.05f;
  ro.oneSidedInterpolation = true;
  ro.linearInterpolationTest = true;
  auto [a, b] = bakeOnThreads(s, 24.0f, ro, 1, 2);
  auto [a3, c] = bakeOnThreads(s, 24.0f, ro, 1, 3);
  EXPECT_GT(a.lighting.passes.front().captured + a.lighting.passes.front().interpolated, size_t(3 * 4096));
  EXPECT_TRUE(sameSh(a.lighting, b.lighting));
  EXPECT_TRUE(sameSh(a.lighting, c.lighting));
  EXPECT_TRUE(sameSh(a.lighting, a3.lighting));
  EXPECT_EQ(a.lighting.captured, c.lighting.captured);
  ro.linearInterpolationTest = false;
  Baked spread = bake(s, 24.0f, ro);
  EXPECT_FALSE(sameSh(a.lighting, spread.lighting)) << "the option must change the decisions on this scene";
}
