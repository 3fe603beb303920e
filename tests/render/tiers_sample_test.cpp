// The courtyard sample sets the shadow tiers apart (docs/tiers.md, "What the sample
// shows"): glim-make-sample's courtyard, baked by glimcook at draft quality, seen
// from its "plaza" camera with --tier esm, hard and static, on GLES2 and on GL3:
//  - esm and hard each differ from static on at least 1 % of the pixels, and that is
//    the dynamic objects' shadows: away from the objects' own pixels, moving the
//    objects out of the level changes the esm and hard frames on at least 1 % of the
//    pixels and the static frame nowhere;
//  - esm and hard differ from each other in the penumbra: the hard shadow is nearly
//    all fully shadowed or fully lit pixels while ESM's has a band of partly lit
//    ones, and the pixels where the two tiers differ crowd along the hard shadow's
//    edges;
//  - glim-tiers prints those shares and draws them in its difference panels.
// Set GLIM_RENDER_DUMP=1 to write the frames to <build>/test-output/render/tiers-sample/.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "tests/render/cooked_sample.h"
#include "tests/render/image_compare.h"
#include "tests/render/tier_level.h"

namespace glim::test {
namespace {

using quality::ShadowTier;
using quality::TierRequest;

constexpr int kWidth = 320, kHeight = 180;
constexpr const char* kCamera = "plaza";
constexpr int kThreshold = 2;  // a pixel differs when a channel is more than 2/255 apart
// Where the dynamic objects go to be "away": far outside the view and the shadow map.
const glm::vec3 kAway(400.0f, 0.0f, 400.0f);

void dump(const std::string& name, const RgbImage& image) {
  const char* v = std::getenv("GLIM_RENDER_DUMP");
  if (!v || std::string(v) != "1") return;
  (void)writePng(testOutputDir("tiers-sample") + "/" + name + ".png", image);
}

glm::mat4 instanceTransform(const format::Instance& instance) { return glm::make_mat4(instance.transform.data()); }

// World bounds of every dynamic instance where the level places it.
std::vector<Box> dynamicBoxes(const format::Level& level) {
  std::vector<Box> boxes;
  for (const format::Instance& inst : level.instances) {
    if (inst.lighting != format::InstanceLighting::Dynamic) continue;
    const format::Mesh& mesh = level.meshes[inst.mesh];
    const glm::mat4 m = instanceTransform(inst);
    Box b{glm::vec3(1e30f), glm::vec3(-1e30f)};
    for (int i = 0; i < 8; ++i) {
      const glm::vec3 corner((i & 1) ? mesh.boundsMax[0] : mesh.boundsMin[0],
                             (i & 2) ? mesh.boundsMax[1] : mesh.boundsMin[1],
                             (i & 4) ? mesh.boundsMax[2] : mesh.boundsMin[2]);
      const glm::vec3 w(m * glm::vec4(corner, 1.0f));
      b.lo = glm::min(b.lo, w);
      b.hi = glm::max(b.hi, w);
    }
    boxes.push_back(b);
  }
  return boxes;
}

// A tier's frame of the plaza camera with the dynamic objects in place and moved away.
struct TierFrames {
  quality::TierChoice tier;
  RgbImage with, without;
};

Result<TierFrames> renderTier(gfx::FeatureLevel api, TierRequest request) {
  const format::Level& level = *cookedCourtyard();
  render::ViewRequest req = viewRequest();
  req.api = api;
  req.tier = request;
  req.width = kWidth;
  req.height = kHeight;
  auto view = render::setupView(level, req);
  if (!view) return view.error();
  auto cam = render::findCameraView(level, kCamera, float(kWidth) / float(kHeight));
  if (!cam) return cam.error();
  TierFrames f;
  f.tier = view->tier;
  auto with = renderRgb(*view, *cam);
  if (!with) return with.error();
  for (size_t i = 0; i < level.instances.size(); ++i) {
    if (level.instances[i].lighting != format::InstanceLighting::Dynamic) continue;
    const glm::mat4 away = glm::translate(glm::mat4(1.0f), kAway) * instanceTransform(level.instances[i]);
    if (Status s = view->renderer->setInstanceTransform(i, away); !s) return s.error();
  }
  auto without = renderRgb(*view, *cam);
  if (!without) return without.error();
  f.with = std::move(*with);
  f.without = std::move(*without);
  const std::string tag = std::string(gfx::featureLevelName(api)) + "_" + quality::requestName(request);
  dump(tag + "_with", f.with);
  dump(tag + "_without", f.without);
  return f;
}

int channelDiff(const RgbImage& a, const RgbImage& b, int x, int y) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a.at(x, y)[c]) - int(b.at(x, y)[c])));
  return d;
}

// Per pixel: whether one of the dynamic objects covers it (with a pixel of margin).
std::vector<bool> objectMask(const format::Level& level) {
  auto cam = render::findCameraView(level, kCamera, float(kWidth) / float(kHeight));
  std::vector<bool> mask(size_t(kWidth) * kHeight, false);
  if (!cam) return mask;
  const std::vector<Box> boxes = dynamicBoxes(level);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      mask[size_t(y) * kWidth + size_t(x)] = boxesCover(*cam, boxes, x, y, kWidth, kHeight);
  return mask;
}

double percent(size_t n, size_t of) { return of ? 100.0 * double(n) / double(of) : 0.0; }

class TiersSample : public testing::TestWithParam<gfx::FeatureLevel> {
 protected:
  void SetUp() override {
    std::string why;
    if (!haveContext(gfx::contextApi(GetParam()), &why))
      GTEST_SKIP() << "no " << gfx::featureLevelName(GetParam()) << " context: " << why;
    ASSERT_TRUE(cookedCourtyard().ok()) << cookedCourtyard().message();
  }
  std::string api() const { return gfx::featureLevelName(GetParam()); }

  // The three tiers, each checked to run as asked (llvmpipe can run every tier).
  void renderAll() {
    const TierRequest requests[3] = {TierRequest::Esm, TierRequest::Hard, TierRequest::Static};
    const ShadowTier expected[3] = {ShadowTier::StaticEsm, ShadowTier::StaticHard, ShadowTier::StaticOnly};
    for (int t = 0; t < 3; ++t) {
      auto f = renderTier(GetParam(), requests[t]);
      ASSERT_TRUE(f.ok()) << f.message();
      ASSERT_EQ(f->tier.tier, expected[t]) << "asked " << quality::requestName(requests[t]);
      frames[t] = std::move(*f);
    }
    objects = objectMask(*cookedCourtyard());
  }
  bool object(int x, int y) const { return objects[size_t(y) * kWidth + size_t(x)]; }

  TierFrames frames[3];  // esm, hard, static
  std::vector<bool> objects;
};

// esm and hard each differ from static on >= 1 % of the pixels, and what differs is
// the dynamic objects' shadows: the static tier draws nothing of the objects outside
// their own pixels, the other two a shadow covering >= 1 % of the frame.
TEST_P(TiersSample, EsmAndHardDrawTheDynamicShadowsThatStaticDoesNot) {
  ASSERT_NO_FATAL_FAILURE(renderAll());
  const TierFrames &esm = frames[0], &hard = frames[1], &stat = frames[2];
  const double esmVsStatic = 100.0 * diffStats(esm.with, stat.with, kThreshold).fractionOver;
  const double hardVsStatic = 100.0 * diffStats(hard.with, stat.with, kThreshold).fractionOver;
  const double esmVsHard = 100.0 * diffStats(esm.with, hard.with, kThreshold).fractionOver;

  // Outside the objects' pixels: what moving the objects away changes, per tier.
  size_t outside = 0, changed[3] = {0, 0, 0};
  int staticMax = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (object(x, y)) continue;
      ++outside;
      for (int t = 0; t < 3; ++t) changed[t] += channelDiff(frames[t].with, frames[t].without, x, y) > kThreshold;
      staticMax = std::max(staticMax, channelDiff(stat.with, stat.without, x, y));
    }
  const size_t pixels = size_t(kWidth) * kHeight;
  std::printf("%s, camera %s, %dx%d: pixels differing by more than %d/255: esm vs static %.2f %%, hard vs static "
              "%.2f %%, esm vs hard %.2f %%\n",
              api().c_str(), kCamera, kWidth, kHeight, kThreshold, esmVsStatic, hardVsStatic, esmVsHard);
  std::printf("%s: the dynamic objects cover %.2f %% of the frame; beyond them, moving them away changes "
              "%.2f %% (esm), %.2f %% (hard), %.2f %% (static, max %d/255)\n",
              api().c_str(), percent(pixels - outside, pixels), percent(changed[0], pixels),
              percent(changed[1], pixels), percent(changed[2], pixels), staticMax);
  RecordProperty(api() + "_esm_vs_static_percent", std::to_string(esmVsStatic));
  RecordProperty(api() + "_hard_vs_static_percent", std::to_string(hardVsStatic));
  RecordProperty(api() + "_esm_vs_hard_percent", std::to_string(esmVsHard));

  EXPECT_GE(esmVsStatic, 1.0) << "esm and static should look clearly different";
  EXPECT_GE(hardVsStatic, 1.0) << "hard and static should look clearly different";
  EXPECT_GE(percent(changed[0], pixels), 1.0) << "esm should draw the dynamic objects' shadows";
  EXPECT_GE(percent(changed[1], pixels), 1.0) << "hard should draw the dynamic objects' shadows";
  EXPECT_LE(staticMax, kThreshold) << "the static tier shows something of the dynamic objects beyond their pixels";
  EXPECT_LT(percent(pixels - outside, pixels), 25.0) << "the objects should leave most of the frame to their shadows";
}

// The penumbra: with its objects moved away as the reference, a pixel's visibility is
// luma(with) / luma(without). The hard tier's dynamic shadow is nearly all fully
// shadowed or fully lit pixels; ESM's has a band of partly lit ones. Where esm and
// hard differ, they do so most densely along the hard shadow's edges.
TEST_P(TiersSample, EsmAndHardDifferInThePenumbra) {
  ASSERT_NO_FATAL_FAILURE(renderAll());
  const TierFrames &esm = frames[0], &hard = frames[1];
  const size_t n = size_t(kWidth) * kHeight;
  auto at = [](int x, int y) { return size_t(y) * kWidth + size_t(x); };
  // Visibility per tier, on pixels beyond the objects that are lit with them away.
  auto visibility = [&](const TierFrames& f, int x, int y) {
    return f.with.luma(x, y) / std::max(f.without.luma(x, y), 1.0f);
  };
  std::vector<bool> measurable(n, false), hardShadow(n, false);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (object(x, y) || hard.without.luma(x, y) < 16.0f) continue;
      measurable[at(x, y)] = true;
      hardShadow[at(x, y)] = visibility(hard, x, y) < 0.9f;
    }
  // The full-shadow visibility: the darkest 10 % of the hard shadow's pixels (sky light only).
  std::vector<float> inShadow;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x)
      if (hardShadow[at(x, y)]) inShadow.push_back(visibility(hard, x, y));
  ASSERT_GE(inShadow.size(), n / 100) << "the hard tier should shadow >= 1 % of the frame";
  std::sort(inShadow.begin(), inShadow.end());
  const float umbra = inShadow[inShadow.size() / 10];
  ASSERT_LT(umbra, 0.7f) << "the hard shadow should be dark";
  // Partly lit: between 25 % and 75 % of the way from the umbra to full light.
  auto partlyLit = [&](const TierFrames& f, int x, int y) {
    const float s = (visibility(f, x, y) - umbra) / (1.0f - umbra);
    return s > 0.25f && s < 0.75f;
  };
  // Shadow edges of the hard tier: measurable pixels on either side of a change of
  // hardShadow between 4-neighbours (a shadow meeting its object is no edge); the band
  // is every measurable pixel within 2 pixels of one.
  std::vector<bool> edge(n, false), band(n, false);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (!measurable[at(x, y)]) continue;
      const int nx[4] = {x - 1, x + 1, x, x}, ny[4] = {y, y, y - 1, y + 1};
      for (int k = 0; k < 4; ++k)
        if (nx[k] >= 0 && ny[k] >= 0 && nx[k] < kWidth && ny[k] < kHeight && measurable[at(nx[k], ny[k])] &&
            hardShadow[at(nx[k], ny[k])] != hardShadow[at(x, y)])
          edge[at(x, y)] = true;
    }
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (!edge[at(x, y)]) continue;
      for (int dy = -2; dy <= 2; ++dy)
        for (int dx = -2; dx <= 2; ++dx) {
          const int bx = x + dx, by = y + dy;
          if (bx >= 0 && by >= 0 && bx < kWidth && by < kHeight && measurable[at(bx, by)]) band[at(bx, by)] = true;
        }
    }
  size_t partial[2] = {0, 0}, shadowed[2] = {0, 0}, bandPixels = 0, restPixels = 0, diffInBand = 0, diffInRest = 0,
         diffAll = 0;
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      if (!measurable[at(x, y)]) continue;
      for (int t = 0; t < 2; ++t) {
        partial[t] += partlyLit(frames[t], x, y);
        shadowed[t] += visibility(frames[t], x, y) < 0.9f;
      }
      const bool differs = channelDiff(esm.with, hard.with, x, y) > kThreshold;
      diffAll += differs;
      (band[at(x, y)] ? bandPixels : restPixels)++;
      (band[at(x, y)] ? diffInBand : diffInRest) += differs;
    }
  const double partialEsm = percent(partial[0], shadowed[0]), partialHard = percent(partial[1], shadowed[1]);
  const double densityBand = percent(diffInBand, bandPixels), densityRest = percent(diffInRest, restPixels);
  std::printf("%s, camera %s, %dx%d: umbra visibility %.2f; partly lit share of the shadowed pixels: esm %.1f %% (%zu "
              "of %zu), hard %.1f %% (%zu of %zu)\n",
              api().c_str(), kCamera, kWidth, kHeight, umbra, partialEsm, partial[0], shadowed[0], partialHard,
              partial[1], shadowed[1]);
  std::printf("%s: esm vs hard differ on %.2f %% of the frame; on %.1f %% of the %zu pixels within 2 px of a "
              "hard shadow edge, on %.2f %% of the %zu others\n",
              api().c_str(), percent(diffAll, n), densityBand, bandPixels, densityRest, restPixels);
  RecordProperty(api() + "_partly_lit_esm_percent", std::to_string(partialEsm));
  RecordProperty(api() + "_partly_lit_hard_percent", std::to_string(partialHard));

  EXPECT_GE(percent(diffAll, n), 0.5) << "esm and hard should differ measurably";
  EXPECT_GE(partialEsm, 2.0 * partialHard + 5.0) << "ESM's shadow should have a penumbra, the hard one an edge";
  EXPECT_LT(partialHard, 15.0) << "the hard shadow should be a hard edge";
  EXPECT_GT(densityBand, 4.0 * densityRest) << "the esm/hard differences should crowd along the shadow edges";
  EXPECT_GE(diffInBand, diffAll / 3) << "at least a third of the esm/hard differences should be at shadow edges";
}

INSTANTIATE_TEST_SUITE_P(Api, TiersSample, testing::Values(gfx::FeatureLevel::Gles2, gfx::FeatureLevel::Gl3),
                         [](const testing::TestParamInfo<gfx::FeatureLevel>& p) {
                           return std::string(gfx::featureLevelName(p.param));
                         });

// glim-tiers on the same level, camera and size prints the shares the frames above
// give, and its second row shows |esm - static| amplified by --diff-gain.
TEST(TiersSampleTool, GlimTiersPrintsTheSharesAndDrawsTheDifference) {
  const gfx::FeatureLevel api = gfx::FeatureLevel::Gl3;
  std::string why;
  if (!haveContext(gfx::contextApi(api), &why)) GTEST_SKIP() << "no GL3 context: " << why;
  if (const char* p = std::getenv("GLIM_TEST_PROVIDER"); p && *p)
    GTEST_SKIP() << "glim-tiers uses the default providers, these frames " << p;
  ASSERT_TRUE(cookedCourtyard().ok()) << cookedCourtyard().message();
  const std::string dir = testOutputDir("tiers-sample");
  const std::string png = dir + "/glim-tiers.png", log = dir + "/glim-tiers.txt";
  const int gain = 8;
  const std::string args = shellQuoted(cookedCourtyardPath()) + " -o " + shellQuoted(png) + " --api gl3 --camera " +
                           kCamera + " --size " + std::to_string(kWidth) + "x" + std::to_string(kHeight) +
                           " --diff-gain " + std::to_string(gain);
  ASSERT_EQ(runBinTool("glim-tiers", args, log), 0) << readTextFile(log);
  const std::string out = readTextFile(log);

  RgbImage f[3];
  const TierRequest requests[3] = {TierRequest::Esm, TierRequest::Hard, TierRequest::Static};
  for (int t = 0; t < 3; ++t) {
    auto r = renderTier(api, requests[t]);
    ASSERT_TRUE(r.ok()) << r.message();
    f[t] = std::move(r->with);
  }
  const struct {
    const char* line;
    int a, b;
  } pairs[] = {{"esm vs static: ", 0, 2}, {"hard vs static: ", 1, 2}, {"esm vs hard: ", 0, 1}};
  for (const auto& pair : pairs) {
    const size_t at = out.find(pair.line);
    ASSERT_NE(at, std::string::npos) << "no '" << pair.line << "' line in:\n" << out;
    const double printed = std::strtod(out.c_str() + at + std::string(pair.line).size(), nullptr);
    const double measured = 100.0 * diffStats(f[pair.a], f[pair.b], kThreshold).fractionOver;
    EXPECT_NEAR(printed, measured, 0.006) << pair.line;
  }

  auto image = readPng(png);
  ASSERT_TRUE(image.ok()) << image.message();
  const int gap = 4;
  ASSERT_EQ(image->width, 3 * kWidth + 2 * gap);
  ASSERT_EQ(image->height, 2 * kHeight + gap);
  // The |esm - static| panel (second row, first column), below its labels.
  size_t mismatches = 0, compared = 0;
  for (int y = kHeight / 3; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const int expected = std::min(255, gain * channelDiff(f[0], f[2], x, y));
      const uint8_t* p = image->at(x, kHeight + gap + y);
      ++compared;
      mismatches += p[0] != expected || p[1] != expected || p[2] != expected;
    }
  EXPECT_EQ(mismatches, 0u) << "of " << compared << " pixels of the |esm - static| panel";
}

}  // namespace
}  // namespace glim::test
