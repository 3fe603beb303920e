// Measured shadow properties of the tiers on the tier test level (not goldens):
//  - the ESM penumbra is wider than the hard shadow's edge (10 %-90 % widths);
//  - static-only draws no shadow of the dynamic box, and keeps the static box's;
//  - GLES2 and GL3 draw the same frame within a stated tolerance;
//  - no frame raises a GL error, for every API x tier x device profile;
//  - texel snapping keeps the dynamic shadow fixed while the camera translates
//    (and an unsnapped projection would not);
//  - instances beyond the dynamic shadow distance use the static-only permutation.
// Set GLIM_RENDER_DUMP=1 to write every frame these tests measure to
// <build>/test-output/render/quality/.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include "runtime/quality/device_profile.h"
#include "tests/render/image_compare.h"
#include "tests/render/tier_level.h"

namespace glim::test {
namespace {

using quality::ShadowTier;
using quality::TierRequest;

constexpr int kSize = 256;  // measurement frames, square

void dump(const std::string& name, const RgbImage& image) {
  const char* v = std::getenv("GLIM_RENDER_DUMP");
  if (!v || std::string(v) != "1") return;
  (void)writePng(testOutputDir("quality") + "/" + name + ".png", image);
}

Result<render::ViewSetup> makeView(gfx::FeatureLevel api, TierRequest tier, const std::string& device,
                                   int size = kSize) {
  const auto& level = tierLevel();
  if (!level) return level.error();
  render::ViewRequest req = viewRequest();
  req.api = api;
  req.tier = tier;
  req.device = device;
  req.width = req.height = size;
  return render::setupView(*level, req);
}

// Where the dynamic box stands when it is "moved away": outside the shadow map and the view.
glm::mat4 awayTransform() { return glm::translate(glm::mat4(1.0f), glm::vec3(80.0f, 0.0f, 80.0f)); }
glm::mat4 bakedTransform() { return glm::translate(glm::mat4(1.0f), tierLevelLayout().dynamicBoxPosition); }

Box dynamicBox(const glm::mat4& transform) {
  const TierLevelLayout& L = tierLevelLayout();
  glm::vec3 t(transform[3]);
  return {t + glm::vec3(-L.dynamicBoxHalf.x, 0.0f, -L.dynamicBoxHalf.z),
          t + glm::vec3(L.dynamicBoxHalf.x, 2.0f * L.dynamicBoxHalf.y, L.dynamicBoxHalf.z)};
}
Box staticBox() { return {tierLevelLayout().staticBoxMin, tierLevelLayout().staticBoxMax}; }

// The ground point the sun's ray through `p` reaches.
glm::vec3 groundShadowOf(const glm::vec3& p) {
  const glm::vec3 d = tierLevelLayout().sunDirection;
  return p + d * (-p.y / d.y);
}

// 10 %-90 % widths (pixels) of the edges of a shadow along row y: the shadow's
// visibility profile is luma(withBox) / luma(withoutBox) on the ground pixels of
// the run around x0 that the box does not cover, normalised so its minimum is 0 and
// the lit ground 1. Appends the width of each side where the run reaches 90 %
// (a side cut off by the box itself has none); false when there is no shadow.
bool edgeWidths(const RgbImage& with, const RgbImage& without, const render::CameraView& cam, const Box& box, int y,
                int x0, std::vector<float>& widths, float& depth) {
  const int w = with.width, h = with.height;
  if (y < 0 || y >= h || x0 < 0 || x0 >= w || boxCovers(cam, box, x0, y, w, h)) return false;
  int a = x0, b = x0;
  while (a > 0 && !boxCovers(cam, box, a - 1, y, w, h)) --a;
  while (b < w - 1 && !boxCovers(cam, box, b + 1, y, w, h)) ++b;
  std::vector<float> s;
  for (int x = a; x <= b; ++x) s.push_back(with.luma(x, y) / std::max(without.luma(x, y), 1.0f));
  const size_t m = size_t(std::min_element(s.begin(), s.end()) - s.begin());
  const float smin = s[m];
  depth = 1.0f - smin;
  if (depth < 0.2f) return false;
  auto n = [&](size_t i) { return (s[i] - smin) / (1.0f - smin); };
  // Walks from the minimum in one direction to the sub-pixel positions where the
  // profile first reaches 10 % and 90 %.
  for (int step : {-1, +1}) {
    float p10 = -1.0f, p90 = -1.0f;
    for (long i = long(m); i + step >= 0 && i + step < long(s.size()); i += step) {
      const float v0 = n(size_t(i)), v1 = n(size_t(i + step));
      auto cross = [&](float level, float& at) {
        if (at < 0.0f && v0 < level && v1 >= level) at = float(i) + float(step) * (level - v0) / (v1 - v0);
      };
      cross(0.1f, p10);
      cross(0.9f, p90);
      if (p90 >= 0.0f) break;
    }
    if (p10 >= 0.0f && p90 >= 0.0f) widths.push_back(std::fabs(p90 - p10));
  }
  return true;
}

float median(std::vector<float> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0f : v[v.size() / 2];
}

// Renders the main camera with the dynamic box in place and moved away.
struct WithWithout {
  RgbImage with, without;
};
Result<WithWithout> renderWithWithout(render::ViewSetup& view, const render::CameraView& cam) {
  const size_t dyn = dynamicInstance(*tierLevel());
  WithWithout r;
  if (Status s = view.renderer->setInstanceTransform(dyn, bakedTransform()); !s) return s.error();
  auto a = renderRgb(view, cam);
  if (!a) return a.error();
  if (Status s = view.renderer->setInstanceTransform(dyn, awayTransform()); !s) return s.error();
  auto b = renderRgb(view, cam);
  if (Status s = view.renderer->setInstanceTransform(dyn, bakedTransform()); !s) return s.error();
  if (!b) return b.error();
  r.with = std::move(*a);
  r.without = std::move(*b);
  return r;
}

class ShadowQuality : public testing::Test {
 protected:
  void SetUp() override {
    std::string why;
    if (!haveContext(platform::Api::GL3, &why)) GTEST_SKIP() << "no GL3 context: " << why;
    ASSERT_TRUE(tierLevel().ok()) << tierLevel().message();
  }
};

// The penumbra of the dynamic box's shadow: ESM (blurred log-space map) against the
// hard single-tap compare on the same map, measured on the rows through the shadow
// of the box's mid-height: GL3 as pc-intel-hd620 (esm-float32, 1024² map over 40 m)
// and GLES2 as ios-sgx543 (esm-half16 on an ES context, 512² map).
TEST_F(ShadowQuality, EsmPenumbraIsWiderThanTheHardEdge) {
  const render::CameraView cam = mainCamera(1.0f);
  const TierLevelLayout& L = tierLevelLayout();
  const Box box = dynamicBox(bakedTransform());
  const glm::vec3 mid = L.dynamicBoxPosition + glm::vec3(0.0f, 0.6f * 2.0f * L.dynamicBoxHalf.y, 0.0f);
  auto g = projectToPixel(cam, groundShadowOf(mid), kSize, kSize);
  ASSERT_TRUE(g.has_value());
  struct Device {
    gfx::FeatureLevel api;
    const char* profile;
  };
  for (const Device& dev : {Device{gfx::FeatureLevel::Gl3, "pc-intel-hd620"}, Device{gfx::FeatureLevel::Gles2, "ios-sgx543"}}) {
    if (!haveContext(gfx::contextApi(dev.api), nullptr)) continue;
    SCOPED_TRACE(dev.profile);
    float widths[2] = {0.0f, 0.0f}, depths[2] = {0.0f, 0.0f};
    const TierRequest tiers[2] = {TierRequest::Esm, TierRequest::Hard};
    for (int t = 0; t < 2; ++t) {
      auto view = makeView(dev.api, tiers[t], dev.profile);
      ASSERT_TRUE(view.ok()) << view.message();
      auto frames = renderWithWithout(*view, cam);
      ASSERT_TRUE(frames.ok()) << frames.message();
      const std::string tag = std::string(gfx::featureLevelName(dev.api)) + "_" + quality::requestName(tiers[t]);
      dump("penumbra_" + tag + "_with", frames->with);
      dump("penumbra_" + tag + "_without", frames->without);
      std::vector<float> all;
      float depthSum = 0.0f;
      int rows = 0;
      for (int dy = -4; dy <= 4; ++dy) {
        float depth = 0.0f;
        if (!edgeWidths(frames->with, frames->without, cam, box, int(g->y) + dy, int(g->x), all, depth)) continue;
        depthSum += depth;
        ++rows;
      }
      ASSERT_GE(all.size(), 5u) << tag << ": too few shadow edges on the rows near pixel (" << g->x << ", " << g->y
                                << ")";
      widths[t] = median(all);
      depths[t] = depthSum / float(rows);
      std::printf("%s on %s (%s, %d² map): shadow edge 10-90 %% width, median of %zu edges on %d rows: %.2f px "
                  "(shadow depth %.2f)\n",
                  tag.c_str(), dev.profile, quality::storageName(view->tier.storage), view->tier.shadowMapSize,
                  all.size(), rows, widths[t], depthSum / float(rows));
      RecordProperty(tag + "_edge_px", std::to_string(widths[t]));
    }
    EXPECT_GT(widths[0], widths[1] + 1.0f) << "esm " << widths[0] << " px vs hard " << widths[1] << " px";
    EXPECT_LT(widths[1], 3.0f) << "the hard edge is a single-tap compare";
    // Wider, not lighter: inside the shadow ESM is as dark as the hard compare (no light
    // bleeding at this occluder-receiver distance).
    EXPECT_NEAR(depths[0], depths[1], 0.03f) << "shadow depth esm " << depths[0] << " vs hard " << depths[1];
  }
}

// Ground pixels that the hard tier shadows with the dynamic box are lit in static-only,
// exactly as without the box; the static box's shadow is there in both.
TEST_F(ShadowQuality, StaticOnlyHasNoDynamicShadowButKeepsTheStaticOne) {
  const render::CameraView cam = mainCamera(1.0f);
  WithWithout hardFrames;
  {  // one context at a time
    auto hardView = makeView(gfx::FeatureLevel::Gl3, TierRequest::Hard, "pc-intel-hd620");
    ASSERT_TRUE(hardView.ok()) << hardView.message();
    auto frames = renderWithWithout(*hardView, cam);
    ASSERT_TRUE(frames.ok()) << frames.message();
    hardFrames = std::move(*frames);
  }
  const WithWithout* hard = &hardFrames;
  auto staticView = makeView(gfx::FeatureLevel::Gl3, TierRequest::Static, "pc-intel-hd620");
  ASSERT_TRUE(staticView.ok()) << staticView.message();
  ASSERT_EQ(staticView->tier.tier, ShadowTier::StaticOnly);
  auto stat = renderWithWithout(*staticView, cam);
  ASSERT_TRUE(stat.ok()) << stat.message();
  dump("static_with", stat->with);
  dump("static_without", stat->without);
  dump("hard_with", hard->with);

  const Box box = dynamicBox(bakedTransform());
  size_t shadowPixels = 0;
  int maxDiff = 0;
  double sumDiff = 0.0, sumLitGap = 0.0;
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      if (!(hard->with.luma(x, y) < hard->without.luma(x, y) - 16.0f) || boxCovers(cam, box, x, y, kSize, kSize))
        continue;
      ++shadowPixels;
      for (int c = 0; c < 3; ++c) {
        int d = std::abs(int(stat->with.at(x, y)[c]) - int(stat->without.at(x, y)[c]));
        maxDiff = std::max(maxDiff, d);
        sumDiff += d;
      }
      sumLitGap += std::fabs(stat->with.luma(x, y) - hard->without.luma(x, y));
    }
  std::printf("dynamic box shadow: %zu ground pixels in the hard tier; static-only there vs without the box: max %d, "
              "mean %.3f /255; vs the hard tier without the box: mean luma gap %.3f /255\n",
              shadowPixels, maxDiff, sumDiff / (3.0 * double(std::max<size_t>(shadowPixels, 1))),
              sumLitGap / double(std::max<size_t>(shadowPixels, 1)));
  ASSERT_GE(shadowPixels, 100u) << "the hard tier should show the dynamic box's shadow on the ground";
  EXPECT_LE(maxDiff, 2) << "static-only shows something of the dynamic box on the ground";
  EXPECT_LE(sumLitGap / double(shadowPixels), 2.0) << "those pixels should be as lit as without the box";

  // The static box's shadow: ground points well inside it against lit ground beside it.
  const Box sb = staticBox();
  const glm::vec3 centre = 0.5f * (sb.lo + sb.hi);
  const glm::vec3 inside = groundShadowOf(glm::vec3(centre.x, 0.5f * sb.hi.y, centre.z));
  const glm::vec3 lit = inside + glm::vec3(0.0f, 0.0f, 2.5f);
  auto patch = [&](const RgbImage& img, const glm::vec3& p) {
    auto px = projectToPixel(cam, p, kSize, kSize);
    EXPECT_TRUE(px.has_value());
    float sum = 0.0f;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        sum += img.luma(std::clamp(int(px->x) + dx, 0, kSize - 1), std::clamp(int(px->y) + dy, 0, kSize - 1));
    return sum / 9.0f;
  };
  const float sIn = patch(stat->with, inside), sLit = patch(stat->with, lit);
  const float hIn = patch(hard->with, inside), hLit = patch(hard->with, lit);
  std::printf("static box shadow: static-only %.1f in shadow vs %.1f lit; hard %.1f vs %.1f (luma /255)\n", sIn, sLit,
              hIn, hLit);
  // Display-referred (filmic, sRGB) values: the shadow keeps the sky light.
  EXPECT_LT(sIn, 0.75f * sLit) << "static-only lost the static box's shadow";
  EXPECT_LT(hIn, 0.75f * hLit);
  EXPECT_NEAR(sIn, hIn, 4.0f) << "the static shadow should look the same in both tiers";
  EXPECT_NEAR(sLit, hLit, 2.0f);
}

// The same frame on both feature levels, for each tier, on an unknown device (the
// capability rule: GL3 esm-float32 c = 80, GLES2 (ES 3.2 context) esm-half16 c = 63;
// hard-depth-texture on both, compared in hardware on GL3 and in the shader on GLES2).
TEST_F(ShadowQuality, Gles2AndGl3Agree) {
  std::string why;
  if (!haveContext(platform::Api::GLES2, &why)) GTEST_SKIP() << "no GLES2 context: " << why;
  const render::CameraView cam = mainCamera(1.0f);
  // Tolerances: mean absolute channel difference (1/255) and fraction of pixels
  // with a channel more than 8/255 apart.
  constexpr double kMeanTolerance = 1.0, kFractionTolerance = 0.01;
  for (TierRequest tier : {TierRequest::Esm, TierRequest::Hard, TierRequest::Static}) {
    RgbImage frames[2];
    std::string storages[2];
    const gfx::FeatureLevel apis[2] = {gfx::FeatureLevel::Gles2, gfx::FeatureLevel::Gl3};
    for (int a = 0; a < 2; ++a) {
      auto view = makeView(apis[a], tier, "");
      ASSERT_TRUE(view.ok()) << view.message();
      storages[a] = quality::storageName(view->tier.storage);
      auto img = renderRgb(*view, cam);
      ASSERT_TRUE(img.ok()) << img.message();
      frames[a] = std::move(*img);
      dump(std::string("agree_") + gfx::featureLevelName(apis[a]) + "_" + quality::requestName(tier), frames[a]);
    }
    const DiffStats d = diffStats(frames[0], frames[1], 8);
    std::printf("%s: gles2 (%s) vs gl3 (%s): mean abs diff %.3f /255, %.3f %% of pixels over 8/255, max %d\n",
                quality::requestName(tier), storages[0].c_str(), storages[1].c_str(), d.meanAbs,
                100.0 * d.fractionOver, d.maxDiff);
    EXPECT_LE(d.meanAbs, kMeanTolerance) << quality::requestName(tier);
    EXPECT_LE(d.fractionOver, kFractionTolerance) << quality::requestName(tier);
  }
}

// Every API x tier x device profile (and the unprofiled device) draws a near and a
// far frame without a GL error: renderFrame checks glGetError itself, renderRgb checks
// again after it and after the read-back.
TEST_F(ShadowQuality, NoGlErrorInAnyCombination) {
  std::vector<std::string> devices = {""};
  for (const quality::DeviceProfile& p : quality::builtinProfiles()) devices.push_back(p.name);
  int drawn = 0, refused = 0;
  for (gfx::FeatureLevel api : {gfx::FeatureLevel::Gles2, gfx::FeatureLevel::Gl3}) {
    if (!haveContext(gfx::contextApi(api), nullptr)) continue;
    for (const std::string& device : devices)
      for (TierRequest tier : {TierRequest::Auto, TierRequest::Esm, TierRequest::Hard, TierRequest::Static}) {
        SCOPED_TRACE(std::string(gfx::featureLevelName(api)) + " " + (device.empty() ? "(no profile)" : device) +
                     " --tier " + quality::requestName(tier));
        const quality::DeviceProfile* p = device.empty() ? nullptr : quality::findProfile(device);
        auto view = makeView(api, tier, device, 64);
        if (api == gfx::FeatureLevel::Gl3 && p && !p->gl3) {
          // A GLES2-only device cannot run the GL3 level: refused before any context.
          EXPECT_FALSE(view.ok());
          ++refused;
          continue;
        }
        ASSERT_TRUE(view.ok()) << view.message();
        for (const render::CameraView& cam :
             {mainCamera(1.0f), lookAtCamera({40.0f, 25.0f, 45.0f}, {0.0f, 0.5f, 0.0f}, 1.0f)}) {
          auto img = renderRgb(*view, cam);
          EXPECT_TRUE(img.ok()) << img.message();
        }
        ++drawn;
      }
  }
  std::printf("%d API x tier x device combinations drawn without a GL error, %d refused (GL3 on a GLES2-only "
              "profile)\n",
              drawn, refused);
  EXPECT_GT(drawn, 0);
}

// The unsnapped projection: what computeShadowProjection would make without rounding
// the light-space centre (x, y only; depth does not matter for the lattice).
glm::mat4 unsnappedLightViewProj(const glm::vec3& sunDirection, const glm::vec3& cameraPosition, float radius) {
  glm::vec3 dir = glm::normalize(sunDirection);
  glm::vec3 up = std::fabs(dir.y) > 0.99f ? glm::vec3(0.0f, 0.0f, 1.0f) : glm::vec3(0.0f, 1.0f, 0.0f);
  glm::mat4 lightView = glm::lookAt(glm::vec3(0.0f), dir, up);
  glm::vec3 c = glm::vec3(lightView * glm::vec4(cameraPosition, 1.0f));
  return glm::ortho(c.x - radius, c.x + radius, c.y - radius, c.y + radius, -100.0f, 100.0f) * lightView;
}

glm::vec2 texelCoord(const glm::mat4& lightViewProj, const glm::vec3& p, int mapSize) {
  glm::vec4 q = lightViewProj * glm::vec4(p, 1.0f);
  return (glm::vec2(q) * 0.5f + 0.5f) * float(mapSize);
}

float fractionalDistance(float v) { return std::fabs(v - std::round(v)); }

// Shadow-map texel snapping. (a) The renderer's own projection, frame after frame,
// while the camera moves by fractions of a texel and by several texels along the
// light's right and up axes: fixed world points keep their position in the map modulo
// whole texels; the unsnapped projection moves them by the fractions. (b) Rendered:
// with the view fixed and only the shadow camera moved, every pixel of the frame stays
// the same; moving the dynamic box by half a texel instead (what an unsnapped lattice
// does to the casters relative to the texels) changes its shadow's pixels.
TEST_F(ShadowQuality, TexelSnappingKeepsTheShadowFixedWhileTheCameraMoves) {
  auto view = makeView(gfx::FeatureLevel::Gl3, TierRequest::Hard, "pc-intel-hd620");
  ASSERT_TRUE(view.ok()) << view.message();
  const format::Level& level = *tierLevel();
  const glm::vec3 sunDir = glm::make_vec3(level.staticShadow.sunDirection.data());
  const int mapSize = view->tier.shadowMapSize;
  const float radius = level.staticShadow.dynamicShadowDistance;
  const render::CameraView base = mainCamera(1.0f);
  const float texel = 2.0f * radius / float(mapSize);
  // Light-space axes in world space.
  const glm::mat4 lightView = glm::lookAt(glm::vec3(0.0f), glm::normalize(sunDir), glm::vec3(0.0f, 1.0f, 0.0f));
  const glm::vec3 right = glm::vec3(glm::inverse(lightView)[0]), up = glm::vec3(glm::inverse(lightView)[1]);
  const std::vector<glm::vec3> points = {{1.8f, 0.0f, 0.9f}, {-2.9f, 0.0f, -2.2f}, {0.3f, 0.0f, 2.7f},
                                         {-1.0f, 1.3f, -6.5f}, {4.0f, 0.0f, -3.0f}};

  ASSERT_TRUE(renderRgb(*view, base).ok());
  const render::ShadowProjection sp0 = view->renderer->shadowProjection();
  EXPECT_NEAR(sp0.texelWorld, texel, 1e-6f);
  const glm::mat4 un0 = unsnappedLightViewProj(sunDir, base.position, radius);
  struct Move {
    float right, up;  // texels
  };
  const Move moves[] = {{0.25f, 0.0f}, {0.5f, 0.3f}, {0.0f, 0.7f}, {3.0f, 0.0f}, {3.7f, -2.4f}, {-6.25f, 5.5f}};
  for (const Move& m : moves) {
    render::CameraView moved = base;
    moved.position += (m.right * right + m.up * up) * texel;
    ASSERT_TRUE(renderRgb(*view, moved).ok());
    const render::ShadowProjection sp1 = view->renderer->shadowProjection();
    const glm::mat4 un1 = unsnappedLightViewProj(sunDir, moved.position, radius);
    float snappedFrac = 0.0f, unsnappedFrac = 0.0f;
    for (const glm::vec3& p : points) {
      const glm::vec2 ds = texelCoord(sp1.lightViewProj, p, mapSize) - texelCoord(sp0.lightViewProj, p, mapSize);
      const glm::vec2 du = texelCoord(un1, p, mapSize) - texelCoord(un0, p, mapSize);
      snappedFrac = std::max({snappedFrac, fractionalDistance(ds.x), fractionalDistance(ds.y)});
      unsnappedFrac = std::max({unsnappedFrac, fractionalDistance(du.x), fractionalDistance(du.y)});
      // The unsnapped map slides by exactly the camera's move.
      EXPECT_NEAR(du.x, -m.right, 2e-3f);
      EXPECT_NEAR(du.y, -m.up, 2e-3f);
    }
    std::printf("camera moved (%.2f, %.2f) texels: fixed points move in the map modulo whole texels by %.4f "
                "(snapped) vs %.4f (unsnapped)\n",
                m.right, m.up, snappedFrac, unsnappedFrac);
    EXPECT_LT(snappedFrac, 2e-3f);
    const float expectFrac = std::max(fractionalDistance(m.right), fractionalDistance(m.up));
    EXPECT_NEAR(unsnappedFrac, expectFrac, 2e-3f);
  }

  // (b) Rendered: main view fixed, only CameraView::position (which places the shadow
  // map) moves by a fraction of a texel and by several texels.
  auto reference = renderRgb(*view, base);
  ASSERT_TRUE(reference.ok());
  for (const Move& m : {Move{0.3f, 0.0f}, Move{0.0f, 0.45f}, Move{3.6f, -1.2f}}) {
    render::CameraView shadowMoved = base;
    shadowMoved.position += (m.right * right + m.up * up) * texel;
    auto img = renderRgb(*view, shadowMoved);
    ASSERT_TRUE(img.ok()) << img.message();
    const DiffStats d = diffStats(*img, *reference, 2);
    std::printf("shadow camera moved (%.2f, %.2f) texels, view fixed: max diff %d /255, %.4f %% of pixels over "
                "2/255\n",
                m.right, m.up, d.maxDiff, 100.0 * d.fractionOver);
    EXPECT_LE(d.maxDiff, 2) << "the dynamic shadow moved with the camera";
  }
  // Sensitivity: the dynamic box moved by half a texel along the light's right axis
  // (casters sliding against the texel lattice, as an unsnapped map would make them)
  // changes shadow pixels on the ground away from the box itself.
  const size_t dyn = dynamicInstance(level);
  const glm::mat4 shifted = glm::translate(bakedTransform(), 0.5f * texel * right);
  ASSERT_TRUE(view->renderer->setInstanceTransform(dyn, shifted).ok());
  auto moved = renderRgb(*view, base);
  ASSERT_TRUE(view->renderer->setInstanceTransform(dyn, bakedTransform()).ok());
  ASSERT_TRUE(moved.ok());
  size_t changed = 0;
  const Box b0 = dynamicBox(bakedTransform()), b1 = dynamicBox(shifted);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      if (boxCovers(base, b0, x, y, kSize, kSize) || boxCovers(base, b1, x, y, kSize, kSize)) continue;
      int d = 0;
      for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(moved->at(x, y)[c]) - int(reference->at(x, y)[c])));
      changed += d > 8;
    }
  std::printf("dynamic box moved by half a texel: %zu ground pixels change by more than 8/255\n", changed);
  EXPECT_GT(changed, 0u) << "the render does not show sub-texel caster moves: the check above proves nothing";
}

// Beyond the dynamic shadow distance (20 m on this level) instances use the
// static-only permutation: counted in FrameStats and visible in permutationReport.
TEST_F(ShadowQuality, InstancesBeyondTheShadowDistanceUseTheStaticOnlyPermutation) {
  struct Case {
    const char* name;
    render::CameraView cam;
    bool someNear, someFar;
  };
  const Case cases[] = {
      {"near", mainCamera(1.0f), true, false},
      {"mixed", lookAtCamera({14.0f, 6.0f, 16.0f}, {0.0f, 0.5f, 0.0f}, 1.0f), true, true},
      {"far", lookAtCamera({40.0f, 25.0f, 45.0f}, {0.0f, 0.5f, 0.0f}, 1.0f), false, true},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    auto view = makeView(gfx::FeatureLevel::Gl3, TierRequest::Esm, "pc-intel-hd620", 64);
    ASSERT_TRUE(view.ok()) << view.message();
    render::FrameStats stats;
    auto img = renderRgb(*view, c.cam, &stats);
    ASSERT_TRUE(img.ok()) << img.message();
    bool dynamicKey = false, staticOnlyKey = false;
    for (const std::string& line : view->renderer->permutationReport()) {
      if (line.find("mesh.frag") == std::string::npos || line.find("depth-only") != std::string::npos) continue;
      if (line.find("lightmap") == std::string::npos && line.find("probe") == std::string::npos) continue;
      const bool shadowed = line.find("esm") != std::string::npos || line.find("hard") != std::string::npos;
      (shadowed ? dynamicKey : staticOnlyKey) = true;
      if (!shadowed) {
        EXPECT_NE(line.find("static-shadow"), std::string::npos) << line;
      }
    }
    std::printf("%s camera: %d draws, %d beyond the shadow distance; permutations with a dynamic shadow: %s, "
                "static-only: %s\n",
                c.name, stats.draws, stats.staticOnlyDraws, dynamicKey ? "yes" : "no", staticOnlyKey ? "yes" : "no");
    EXPECT_GT(stats.draws, 0);
    EXPECT_EQ(stats.staticOnlyDraws > 0, c.someFar);
    EXPECT_EQ(stats.staticOnlyDraws < stats.draws, c.someNear);
    EXPECT_EQ(staticOnlyKey, c.someFar);
    EXPECT_EQ(dynamicKey, c.someNear);
  }
}

}  // namespace
}  // namespace glim::test
