// The whole bake: a Level with lightmap pages, deterministic bytes, what is skipped,
// and the gazebo asset (lightmapper.h's scene) baking without warnings.
#include <gtest/gtest.h>

#include <filesystem>

#include <OpenImageIO/imageio.h>

#include "tests/support/gazebo_grid.h"
#include "tests/support/lightmap_error.h"
#include "tests/support/scene_builders.h"
#include "cooker/bake/bake_level.h"
#include "cooker/import/import.h"
#include "cooker/pack/encode_level.h"
#include "cooker/radiosity/radiosity.h"
#include "runtime/format/reader.h"

namespace {

using namespace glim;
using namespace glim::cook;

Scene courtyardLike() {
  Scene s;
  int grey = test::addMaterial(s, glm::vec3(0.6f));
  int lamp = test::addMaterial(s, glm::vec3(0.6f), glm::vec3(4.0f));
  test::addGround(s, 6.0f, grey);
  test::addBox(s, {-1, 0, -1}, {1, 2, 1}, false, grey);
  test::addBox(s, {2, 0, 2}, {2.5f, 0.5f, 2.5f}, false, lamp);
  s.sky.type = SkyType::Constant;
  s.sky.radiance = glm::vec3(0.5f, 0.6f, 0.8f);
  PunctualLight sun;
  sun.type = PunctualType::Directional;
  sun.direction = glm::normalize(glm::vec3(0.4f, -1.0f, 0.3f));
  sun.intensity = 3.0f;
  s.lights.push_back(sun);
  Instance dyn;  // a dynamic object: not lightmapped, not in the bake
  dyn.mesh = 1;
  dyn.dynamic = true;
  dyn.transform[3] = glm::vec4(4, 0, 4, 1);
  s.instances.push_back(dyn);
  return s;
}

BakeOptions fastOptions() {
  BakeOptions o;
  o.cubeResolution = 8;
  o.bounces = 2;
  o.texelsPerMeter = 2.0f;
  return o;
}

TEST(Bake, ProducesLightmapPagesAndLightmappedInstances) {
  Scene s = courtyardLike();
  BakeReport report;
  auto level = bakeLevel(s, fastOptions(), report);
  ASSERT_TRUE(level.ok()) << level.message();
  ASSERT_EQ(level->lightmapPages.size(), 1u);
  const auto& page = level->lightmapPages[0];
  EXPECT_EQ(page.image0.size(), size_t(page.width) * page.height * 4);
  EXPECT_TRUE(level->meta.bakedEffects & format::kBakedLightmap);
  EXPECT_GT(level->meta.lumaMax, 0.0f);
  size_t lightmapped = 0, dynamic = 0;
  for (const auto& inst : level->instances) {
    if (inst.lighting == format::InstanceLighting::Lightmapped) {
      ++lightmapped;
      EXPECT_EQ(inst.lightmapPage, 0u);
      EXPECT_GT(inst.lightmapScaleOffset[0], 0.0f);
    }
    dynamic += inst.lighting == format::InstanceLighting::Dynamic;
  }
  EXPECT_EQ(lightmapped, 3u);
  EXPECT_EQ(dynamic, 1u);
  EXPECT_EQ(report.passes.size(), 3u);  // emitters + 2 bounces
  EXPECT_GT(report.validTexels, 100u);
  uint64_t passRays = 0;
  for (const PassReport& p : report.passes) passRays += p.rays;
  EXPECT_GT(report.rays, passRays) << "lightmap passes plus the probes";
  // The default preset traces fewer rays in the reflected-light pass (pass 3 here; pass 2 carries the sun).
  EXPECT_LT(report.passes[2].rays, report.passes[0].rays);
  // The dynamic object calls for an irradiance volume around it.
  ASSERT_FALSE(level->probeGrids.empty());
  EXPECT_TRUE(level->meta.bakedEffects & format::kBakedProbes);
  EXPECT_GT(report.probes, 0u);
  // The level survives encoding and the validating reader.
  auto bytes = pack::encodeLevel(*level);
  ASSERT_TRUE(bytes.ok()) << bytes.message();
  auto back = format::readLevel(bytes->data(), bytes->size(), "bake.glim");
  ASSERT_TRUE(back.ok()) << back.message();
  EXPECT_EQ(back->lightmapPages, level->lightmapPages);
}

TEST(Bake, StaticShadowDistanceFieldFillsTheSpareChannel) {
  Scene s = courtyardLike();
  // Probes around the block, down to its shadow on the ground (the sun travels +x, +z).
  s.probeVolumes.push_back({glm::vec3(-3.0f, 0.25f, -3.0f), glm::vec3(3.0f, 2.25f, 3.0f), 0.5f});
  BakeOptions o = fastOptions();
  o.shadowMapResolution = 1024;
  BakeReport report;
  auto level = bakeLevel(s, o, report);
  ASSERT_TRUE(level.ok()) << level.message();
  EXPECT_TRUE(level->meta.bakedEffects & format::kBakedStaticShadow);
  EXPECT_EQ(level->staticShadow.shadowMapSize, 1024u);
  EXPECT_GT(level->staticShadow.dfGridSamples, 0u);
  // The 2 m block casts a shadow on the ground: the DF channel (image1.b) holds texels
  // well inside the shadow, well inside the light, and some near the edge.
  const auto& img = level->lightmapPages[0].image1;
  size_t dark = 0, lit = 0, edge = 0;
  for (size_t i = 0; i < img.size(); i += 4) {
    dark += img[i + 2] < 32;
    lit += img[i + 2] > 224;
    edge += img[i + 2] > 96 && img[i + 2] < 160;
  }
  EXPECT_GT(dark, 10u);
  EXPECT_GT(lit, 100u);
  EXPECT_GT(edge, 5u);
  EXPECT_GT(report.shadowEdgeTexels, 0u);
  // Probes take their sun shadow from the same map: the block shades some of them.
  size_t shadowed = 0, sunlit = 0;
  for (const auto& g : level->probeGrids)
    for (const auto& p : g.probes) {
      shadowed += p.shadow < 128;
      sunlit += p.shadow >= 128;
    }
  EXPECT_GT(shadowed, 0u);
  EXPECT_GT(sunlit, shadowed);
}

TEST(Bake, LightmapBytesAreIdenticalForOneAndTwoThreads) {
  Scene s = courtyardLike();
  BakeOptions o = fastOptions();
  o.quality = BakeQuality::High;  // jitter on
  o.cubeResolution = 8;
  o.threads = 1;
  BakeReport r1, r2;
  auto a = bakeLevel(s, o, r1);
  o.threads = 2;
  auto b = bakeLevel(s, o, r2);
  ASSERT_TRUE(a.ok() && b.ok());
  auto ea = pack::encodeLevel(*a), eb = pack::encodeLevel(*b);
  ASSERT_TRUE(ea.ok() && eb.ok());
  EXPECT_EQ(a->lightmapPages, b->lightmapPages);
  EXPECT_EQ(*ea, *eb) << "the whole file, byte for byte";
}

TEST(Bake, NothingLightmappedSkipsTheLightmapAndSaysWhy) {
  Scene s = courtyardLike();
  for (auto& inst : s.instances) inst.lightmapped = false;
  BakeReport report;
  auto level = bakeLevel(s, fastOptions(), report);
  ASSERT_TRUE(level.ok());
  EXPECT_TRUE(level->lightmapPages.empty());
  EXPECT_FALSE(level->meta.bakedEffects & format::kBakedLightmap);
  ASSERT_FALSE(report.notes.empty());
  EXPECT_NE(report.notes[0].find("nothing is lightmapped"), std::string::npos);
  // Probes still light the (now probe-lit) statics and the dynamic object, from the sky.
  EXPECT_FALSE(level->probeGrids.empty());
}

TEST(Bake, AbsurdOptionsAreRefusedWithAMessage) {
  Scene s = courtyardLike();
  BakeOptions o = fastOptions();
  o.cubeResolution = 100000;
  BakeReport report;
  auto level = bakeLevel(s, o, report);
  ASSERT_FALSE(level.ok());
  EXPECT_NE(level.message().find("cube-res"), std::string::npos);
}

TEST(Bake, CaptureOptionsOutOfRangeAreRefusedWithAMessage) {
  Scene s = courtyardLike();
  BakeReport report;
  BakeOptions o = fastOptions();
  o.interpolationPasses = 9;
  auto level = bakeLevel(s, o, report);
  ASSERT_FALSE(level.ok());
  EXPECT_NE(level.message().find("--interpolation"), std::string::npos);
  o = fastOptions();
  o.interpolationThreshold = -0.5f;
  level = bakeLevel(s, o, report);
  ASSERT_FALSE(level.ok());
  EXPECT_NE(level.message().find("--interpolation-threshold"), std::string::npos);
}

TEST(Bake, DefaultQualityInterpolatesAndThresholdZeroCapturesEveryTexel) {
  Scene s = courtyardLike();
  BakeReport interp;
  ASSERT_TRUE(bakeLevel(s, fastOptions(), interp).ok());
  ASSERT_FALSE(interp.passes.empty());
  EXPECT_GT(interp.passes.front().interpolated, 0u);
  EXPECT_NE(interp.sampler.find("hemisphere"), std::string::npos) << interp.sampler;
  BakeOptions o = fastOptions();
  o.interpolationThreshold = 0.0f;
  BakeReport full;
  ASSERT_TRUE(bakeLevel(s, o, full).ok());
  EXPECT_EQ(full.passes.front().interpolated, 0u);
  EXPECT_EQ(full.passes.front().captured, interp.passes.front().captured + interp.passes.front().interpolated);
  EXPECT_LT(interp.passes.front().rays, full.passes.front().rays);
}

TEST(Bake, AdaptiveRaysAndOneSidedInterpolationAreOptInAndDeterministic) {
  Scene s = courtyardLike();
  BakeReport plain;
  auto base = bakeLevel(s, fastOptions(), plain);
  ASSERT_TRUE(base.ok()) << base.message();
  for (const PassReport& p : plain.passes) EXPECT_EQ(p.earlyStops, 0u) << "off unless asked for";
  EXPECT_EQ(plain.sampler.find("adaptive"), std::string::npos) << plain.sampler;
  BakeOptions o = fastOptions();
  o.adaptiveRays = true;
  o.oneSidedInterpolation = true;
  o.threads = 1;
  BakeReport r1, r2;
  auto a = bakeLevel(s, o, r1);
  o.threads = 2;
  auto b = bakeLevel(s, o, r2);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_NE(r1.sampler.find("one-sided"), std::string::npos) << r1.sampler;
  EXPECT_NE(r1.sampler.find("adaptive rays"), std::string::npos) << r1.sampler;
  EXPECT_GT(r1.passes.front().earlyStops, 0u) << "the courtyard's open ground sees only sky";
  EXPECT_LT(r1.rays, plain.rays);
  EXPECT_EQ(a->lightmapPages, b->lightmapPages);
}

TEST(Bake, AdaptiveRayOptionsOutOfPlaceAreRefusedWithAMessage) {
  Scene s = courtyardLike();
  BakeReport report;
  BakeOptions o = fastOptions();
  o.adaptiveRays = true;
  o.adaptiveTolerance = 2.0f;
  auto level = bakeLevel(s, o, report);
  ASSERT_FALSE(level.ok());
  EXPECT_NE(level.message().find("--adaptive-tolerance"), std::string::npos) << level.message();
  o = fastOptions();
  o.adaptiveRays = true;
  o.sampler = CaptureSampler::Cube;
  level = bakeLevel(s, o, report);
  ASSERT_FALSE(level.ok());
  EXPECT_NE(level.message().find("--adaptive-rays needs the hemisphere sampler"), std::string::npos) << level.message();
}

// The 8-bit single-channel PNG at `path`, or empty.
std::vector<uint8_t> readGreyPng(const std::string& path, int& width) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) return {};
  const OIIO::ImageSpec& spec = in->spec();
  width = spec.width;
  std::vector<uint8_t> px(size_t(spec.width) * size_t(spec.height) * size_t(spec.nchannels));
  if (!in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::UINT8, px.data())) return {};
  return spec.nchannels == 1 ? px : std::vector<uint8_t>{};
}

TEST(Bake, DumpWritesEveryImageAndWhereInterpolationCaptured) {
  Scene s = courtyardLike();
  for (float threshold : {-1.0f, 0.0f}) {  // the preset's interpolation; threshold 0 = capture everything
    BakeOptions o = fastOptions();
    o.texelsPerMeter = 6.0f;
    o.interpolationThreshold = threshold;
    o.dumpDir = testing::TempDir() + "/bake_dump_" + std::to_string(int(threshold));
    std::filesystem::remove_all(o.dumpDir);
    BakeReport report;
    auto level = bakeLevel(s, o, report);
    ASSERT_TRUE(level.ok()) << level.message();
    for (const char* f : {"page0/irradiance.exr", "page0/sh.exr", "page0/irradiance_pass1.exr", "page0/valid.png",
                          "page0/captured.png", "page0/lightmap0.png", "page0/lightmap1.png", "probes.csv"})
      EXPECT_TRUE(std::filesystem::exists(o.dumpDir + "/" + f)) << f;
    int width = 0;
    const std::vector<uint8_t> valid = readGreyPng(o.dumpDir + "/page0/valid.png", width);
    const std::vector<uint8_t> captured = readGreyPng(o.dumpDir + "/page0/captured.png", width);
    ASSERT_EQ(captured.size(), valid.size());
    ASSERT_FALSE(captured.empty());
    size_t nCaptured = 0, nInterpolated = 0;
    for (size_t i = 0; i < captured.size(); ++i) {
      const bool isValid = valid[i] == 255 || valid[i] == 160;
      EXPECT_EQ(captured[i] != 0, isValid) << i;
      nCaptured += captured[i] == 255;
      nInterpolated += captured[i] == 128;
    }
    EXPECT_GT(nCaptured, 0u);
    if (threshold == 0.0f) EXPECT_EQ(nInterpolated, 0u) << "threshold 0 captures every texel";
    else EXPECT_GT(nInterpolated, nCaptured / 2) << "the preset interpolates a large share of a mostly open courtyard";
  }
}

TEST(Bake, GazeboBakesWithoutWarnings) {
  const std::string path = GLIM_SHARED_DIR "/assets/gazebo/gazebo.gltf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path << " (../shared absent)";
  auto scene = importScene(path);
  ASSERT_TRUE(scene.ok()) << scene.message();
  EXPECT_TRUE(scene->warnings.empty()) << scene->warnings.front();
  BakeOptions o;
  o.cubeResolution = 4;
  o.bounces = 0;
  o.texelsPerMeter = 40.0f;  // a coarse version of the 654² atlas, to keep the test short
  BakeReport report;
  auto level = bakeLevel(*scene, o, report);
  ASSERT_TRUE(level.ok()) << level.message();
  EXPECT_TRUE(report.warnings.empty()) << report.warnings.front();
  for (const auto& [k, v] : level->meta.entries) EXPECT_NE(k, "warning") << v;
  EXPECT_EQ(level->lightmapPages.size(), 1u);
  EXPECT_GT(report.validTexels, 5000u);
}

// A 3 × 3 grid of the gazebo at draft: the corner instances' ratios rise toward the centre's
// for many passes (docs/performance.md "Scaling"). With the tail's ceiling the rising series
// take a tail and the bake stops sooner than with the settled series alone, and it still
// keeps --bounces auto's promise against the plain series run to convergence with the same
// passes (same seeds and rays): the total within ε (10⁻³ at draft), every valid texel within 1 %.
TEST(Bake, AGazeboGridsRisingInstancesTakeTheirTailUnderTheSettledOnesRatio) {
  const std::string path = GLIM_SHARED_DIR "/assets/gazebo/gazebo.gltf";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no " << path << " (../shared absent)";
  auto scene = importScene(path);
  ASSERT_TRUE(scene.ok()) << scene.message();
  ASSERT_GT(test::gridTheGazebo(*scene, 3), 0.0f);
  BakeOptions o;
  o.quality = BakeQuality::Draft;
  o.texelsPerMeter = 24.0f;
  o.threads = 2;
  struct Run {
    BakeDetail detail;
    size_t passes = 0;
  };
  auto run = [&](const std::function<void(RadiosityOptions&)>& adjust) {
    BakeHooks hooks;
    hooks.adjustRadiosity = adjust;
    std::vector<BakeReport> reports;
    Run r;
    auto levels = bakeLevels(*scene, o, {o.pack.target}, reports, &r.detail, &hooks);
    EXPECT_TRUE(levels.ok()) << levels.message();
    r.passes = r.detail.lighting.passes.size();
    return r;
  };
  const Run ceiling = run([](RadiosityOptions&) {});
  const Run settled = run([](RadiosityOptions& ro) { ro.tailCeiling = false; });
  const Run plain = run([](RadiosityOptions& ro) {
    ro.bounceExtrapolation = false;
    ro.bounces = 40;
  });
  EXPECT_GE(ceiling.detail.lighting.tail.underCeiling, 1u);
  EXPECT_EQ(settled.detail.lighting.tail.underCeiling, 0u);
  EXPECT_LT(ceiling.passes, settled.passes);
  const test::RelativeError withCeiling = test::relativeIrradianceError(ceiling.detail, plain.detail),
                             withoutCeiling = test::relativeIrradianceError(settled.detail, plain.detail);
  EXPECT_GT(withCeiling.texels, 20000u);
  EXPECT_LT(std::abs(withCeiling.total), 1e-3);
  EXPECT_LT(withCeiling.worst, 0.01);
  std::printf("3 x 3 gazebo grid against the plain series: %zu passes with the ceiling (RMS %.3f %%, max %.3f %%, total %+.3f %%), "
              "%zu without (RMS %.3f %%, max %.3f %%, total %+.3f %%)\n",
              ceiling.passes, 100.0 * withCeiling.rms, 100.0 * withCeiling.worst, 100.0 * withCeiling.total, settled.passes,
              100.0 * withoutCeiling.rms, 100.0 * withoutCeiling.worst, 100.0 * withoutCeiling.total);
}

}  // namespace
