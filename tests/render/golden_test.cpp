// Golden images: the tier test level from the main camera, 128x128, for each
// feature level x shadow tier (gles2/gl3 x esm/hard/static), compared with the
// layered tolerances of image_compare.h (strict 2/255, else a 1-pixel shift within
// 4/255, else 3x3-blurred with at most 0.5 % of pixels over 8/255).
//
// How the goldens were made: on Debian 12 with Mesa 22.3.6 llvmpipe through EGL
// surfaceless (the first provider that works), by
//   GLIM_UPDATE_GOLDENS=1 build/bin/test_render --gtest_filter='*Golden*'
// which writes tests/render/golden/<api>_<tier>.png from the same code path the
// comparison uses. The device profiles pin the storages whatever extensions the
// driver adds: GLES2 renders as ios-sgx543 (esm: esm-half16, c = 63, 512² map;
// hard: hard-depth-texture), GL3 as pc-intel-hd620 (esm: esm-float32, c = 80,
// 1024² map; hard: hard-depth-texture with hardware compare); gles2_esm_rgba8 renders
// as ios-sgx535 --tier esm (esm-rgba8, c = 80, 512² map: the shader-filtered ESM).
// OSMesa (GLIM_TEST_PROVIDER=osmesa) has no half-float textures on its desktop GLES2
// stand-in, so ios-sgx543 gets esm-rgba8 there and gles2_esm skips (its storage
// differs by design); every other golden matches OSMesa strictly. The level is baked in
// the test (deterministic for any thread count), so a golden changes only when the
// bake, the renderer, the shaders or the driver change: rerun the command above,
// look at the new images and commit them with the change that caused them.
//
// On a mismatch the actual, expected and an 8x amplified difference image are
// written under <build>/test-output/render/golden/ (or $TMPDIR/glim-test-output),
// and the failure message prints that directory.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <ostream>

#include "tests/render/image_compare.h"
#include "tests/render/tier_level.h"

namespace glim::test {
namespace {

struct GoldenCase {
  gfx::FeatureLevel api;
  quality::TierRequest tier;
  const char* device;
  quality::ShadowTier expectTier;
  quality::ShadowStorage storage;  // what the golden was made with
  const char* suffix;              // "" or "_<storage>" where one API x tier has two goldens
};

std::string caseName(const GoldenCase& c) {
  return std::string(gfx::featureLevelName(c.api)) + "_" + quality::requestName(c.tier) + c.suffix;
}
// For gtest's test listing (ctest names), instead of the struct's bytes.
void PrintTo(const GoldenCase& c, std::ostream* os) {
  *os << caseName(c) << " on " << c.device << " (" << quality::storageName(c.storage) << ")";
}

constexpr int kGoldenSize = 128;

std::string goldenPath(const std::string& name) {
  return std::string(GLIM_SOURCE_DIR) + "/tests/render/golden/" + name + ".png";
}

bool updatingGoldens() {
  const char* v = std::getenv("GLIM_UPDATE_GOLDENS");
  return v && std::string(v) == "1";
}

class Golden : public testing::TestWithParam<GoldenCase> {};

TEST_P(Golden, MatchesTheGoldenImage) {
  const GoldenCase& c = GetParam();
  std::string why;
  if (!haveContext(gfx::contextApi(c.api), &why)) GTEST_SKIP() << "no context: " << why;
  const auto& level = tierLevel();
  ASSERT_TRUE(level.ok()) << level.message();
  render::ViewRequest req = viewRequest();
  req.api = c.api;
  req.tier = c.tier;
  req.device = c.device;
  req.width = req.height = kGoldenSize;
  auto view = render::setupView(*level, req);
  ASSERT_TRUE(view.ok()) << view.message();
  ASSERT_EQ(view->tier.tier, c.expectTier) << quality::tierName(view->tier.tier);
  if (view->tier.storage != c.storage)
    GTEST_SKIP() << "the golden was made with " << quality::storageName(c.storage) << "; this context gives "
                 << quality::storageName(view->tier.storage) << " (" << view->context->providerName()
                 << "), whose image differs by design";
  auto image = renderRgb(*view, mainCamera(1.0f));
  ASSERT_TRUE(image.ok()) << image.message();

  const std::string name = caseName(c);
  const std::string path = goldenPath(name);
  if (updatingGoldens()) {
    Status s = writePng(path, *image);
    ASSERT_TRUE(s.ok()) << s.message();
    std::printf("updated %s (%s, %s)\n", path.c_str(), view->explanation()[1].c_str(),
                view->explanation()[2].c_str());
    return;
  }
  const std::string outDir = testOutputDir("golden");
  const std::string actualPath = outDir + "/" + name + "_actual.png";
  if (!std::filesystem::exists(path)) {
    (void)writePng(actualPath, *image);
    FAIL() << "no golden " << path << "; the frame is in " << actualPath
           << " (GLIM_UPDATE_GOLDENS=1 writes the goldens)";
  }
  auto expected = readPng(path);
  ASSERT_TRUE(expected.ok()) << expected.message();
  const CompareResult r = compareImages(*image, *expected);
  RecordProperty("match", matchLevelName(r.level));
  std::printf("%s: %s\n", name.c_str(), r.summary().c_str());
  if (r.level == MatchLevel::Different) {
    (void)writePng(actualPath, *image);
    (void)writePng(outDir + "/" + name + "_expected.png", *expected);
    if (r.sizeMismatch.empty()) (void)writePng(outDir + "/" + name + "_diff.png", diffImage(*image, *expected));
    FAIL() << name << " differs from " << path << ": " << r.summary() << "\nactual, expected and diff (x8) in "
           << outDir;
  }
}

INSTANTIATE_TEST_SUITE_P(
    ApiTier, Golden,
    testing::Values(
        GoldenCase{gfx::FeatureLevel::Gles2, quality::TierRequest::Esm, "ios-sgx543", quality::ShadowTier::StaticEsm,
                   quality::ShadowStorage::EsmHalf16, ""},
        GoldenCase{gfx::FeatureLevel::Gles2, quality::TierRequest::Esm, "ios-sgx535", quality::ShadowTier::StaticEsm,
                   quality::ShadowStorage::EsmRgba8, "_rgba8"},
        GoldenCase{gfx::FeatureLevel::Gles2, quality::TierRequest::Hard, "ios-sgx543", quality::ShadowTier::StaticHard,
                   quality::ShadowStorage::HardDepthTexture, ""},
        GoldenCase{gfx::FeatureLevel::Gles2, quality::TierRequest::Static, "ios-sgx543",
                   quality::ShadowTier::StaticOnly, quality::ShadowStorage::None, ""},
        GoldenCase{gfx::FeatureLevel::Gl3, quality::TierRequest::Esm, "pc-intel-hd620", quality::ShadowTier::StaticEsm,
                   quality::ShadowStorage::EsmFloat32, ""},
        GoldenCase{gfx::FeatureLevel::Gl3, quality::TierRequest::Hard, "pc-intel-hd620",
                   quality::ShadowTier::StaticHard, quality::ShadowStorage::HardDepthTexture, ""},
        GoldenCase{gfx::FeatureLevel::Gl3, quality::TierRequest::Static, "pc-intel-hd620",
                   quality::ShadowTier::StaticOnly, quality::ShadowStorage::None, ""}),
    [](const testing::TestParamInfo<GoldenCase>& param) { return caseName(param.param); });

// The tolerances are tight enough to tell the tiers apart: each pair of committed
// goldens of one API compares as different, so a renderer drawing the wrong tier
// cannot pass as a small rasterisation difference. (Needs no GL context.)
TEST(GoldenTolerances, TheTiersOfOneApiAreToldApart) {
  for (const char* api : {"gles2", "gl3"}) {
    const std::string names[3] = {std::string(api) + "_esm", std::string(api) + "_hard", std::string(api) + "_static"};
    RgbImage images[3];
    for (int i = 0; i < 3; ++i) {
      auto img = readPng(goldenPath(names[i]));
      ASSERT_TRUE(img.ok()) << img.message();
      images[i] = std::move(*img);
    }
    for (int i = 0; i < 3; ++i)
      for (int j = i + 1; j < 3; ++j) {
        const CompareResult r = compareImages(images[i], images[j]);
        std::printf("%s vs %s: %s\n", names[i].c_str(), names[j].c_str(), r.summary().c_str());
        EXPECT_EQ(r.level, MatchLevel::Different) << names[i] << " vs " << names[j] << ": " << r.summary();
      }
  }
}

// The goldens hold on a machine with another core count: the bake they are drawn
// from is the same level, bit for bit, on one thread as on all of them.
TEST(GoldenDeterminism, TheLevelBakesIdenticallyOnOneThread) {
  const auto& level = tierLevel();
  ASSERT_TRUE(level.ok()) << level.message();
  auto single = bakeTierLevel(1);
  ASSERT_TRUE(single.ok()) << single.message();
  EXPECT_TRUE(*single == *level) << "the one-thread bake differs from the shared one";
  EXPECT_EQ(single->lightmapPages, level->lightmapPages);
}

// llvmpipe is deterministic: the same frame from two renderers (two contexts) is
// bit-identical. A golden that cannot be reproduced in one process could not be
// reproduced on another machine either.
TEST(GoldenDeterminism, TwoRenderersDrawIdenticalFrames) {
  std::string why;
  if (!haveContext(platform::Api::GL3, &why)) GTEST_SKIP() << "no context: " << why;
  const auto& level = tierLevel();
  ASSERT_TRUE(level.ok()) << level.message();
  render::ViewRequest req = viewRequest();
  req.api = gfx::FeatureLevel::Gl3;
  req.tier = quality::TierRequest::Esm;
  req.device = "pc-intel-hd620";
  req.width = req.height = kGoldenSize;
  RgbImage frames[2];
  for (RgbImage& f : frames) {
    auto view = render::setupView(*level, req);
    ASSERT_TRUE(view.ok()) << view.message();
    auto image = renderRgb(*view, mainCamera(1.0f));
    ASSERT_TRUE(image.ok()) << image.message();
    // A second frame of the same renderer too (state left by the first must not matter).
    auto again = renderRgb(*view, mainCamera(1.0f));
    ASSERT_TRUE(again.ok()) << again.message();
    EXPECT_EQ(image->rgb, again->rgb) << "two frames of one renderer differ";
    f = std::move(*image);
  }
  EXPECT_EQ(frames[0].rgb, frames[1].rgb) << "two renderers differ: " << compareImages(frames[0], frames[1]).summary();
}

}  // namespace
}  // namespace glim::test
