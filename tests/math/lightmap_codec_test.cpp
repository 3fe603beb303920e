// Lightmap texel encode/decode: quantisation bounds, black, extreme dynamic range.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "cooker/encode/luma_range.h"
#include "runtime/math/lightmap_codec.h"

namespace {

using namespace glim::math;

constexpr float kHalfLsb = 0.5f / 255.0f;

// A physically valid SH (non-negative radiance): a mix of a constant and a delta lobe.
Sh1Rgb randomRadiance(std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  glm::vec3 dir = glm::normalize(glm::vec3(u(rng) - 0.5f, u(rng) - 0.5f, u(rng) - 0.5f) + glm::vec3(1e-4f));
  glm::vec3 ambient(u(rng), u(rng), u(rng));
  glm::vec3 lobe = glm::vec3(u(rng), u(rng), u(rng)) * 3.0f;
  auto y = shBasis<float>(dir);
  Sh1Rgb s;
  s.c[0] = ambient * float(4.0 * 3.14159265358979 * kShY0) + lobe * y[0];
  for (int i = 1; i < 4; ++i) s.c[i] = lobe * y[i];
  return s;
}

TEST(LightmapCodec, EveryChannelWithinHalfLsbOfItsEncodedRange) {
  std::mt19937 rng(1234);
  const float maxLuma = 6.0f;
  for (int it = 0; it < 20000; ++it) {
    Sh1Rgb s = randomRadiance(rng);
    glm::vec3 n = glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f));
    LightmapEncodeFlags flags;
    LightmapTexel8 t = encodeLightmapTexel(s, n, maxLuma, 200, &flags);
    DecodedLightmapTexel d = decodeLightmapTexel(t, maxLuma);
    float l0 = luma(s.c[0]);
    if (flags.clippedL0) continue;
    ASSERT_FALSE(flags.clippedL1) << "valid radiance must respect the sqrt(3) bound";
    // L0 in its sqrt-encoded domain.
    EXPECT_LE(std::fabs(std::sqrt(d.luma.c[0] / maxLuma) - std::sqrt(l0 / maxLuma)), kHalfLsb + 1e-6f);
    // L1/L0 in its [-sqrt3, sqrt3] range, mapped to [0, 1].
    glm::vec3 l1(luma(s.c[3]), luma(s.c[1]), luma(s.c[2]));
    glm::vec3 ratio = l1 / l0;
    glm::vec3 decoded(t.a[1], t.a[2], t.a[3]);
    for (int i = 0; i < 3; ++i) {
      float exact = ratio[i] / float(kShL1Bound) * 0.5f + 0.5f;
      EXPECT_LE(std::fabs(decoded[i] / 255.0f - exact), kHalfLsb + 1e-6f);
    }
    // Chromaticity of the irradiance along the normal; of L0 where that irradiance is black
    // (an L1 lobe pointing away from the normal rings negative).
    glm::vec3 e = glm::max(shIrradiance(s, n), glm::vec3(0.0f));
    glm::vec2 c = chromaticity(luma(e) > 1e-6f * l0 ? e : s.c[0]);
    EXPECT_LE(std::fabs(t.b[0] / 255.0f - c.x), kHalfLsb + 1e-6f);
    EXPECT_LE(std::fabs(t.b[1] / 255.0f - c.y), kHalfLsb + 1e-6f);
    EXPECT_EQ(t.b[2], 200);
  }
}

TEST(LightmapCodec, DecodedIrradianceTracksTheExactOne) {
  std::mt19937 rng(99);
  const float maxLuma = 6.0f;
  double worst = 0.0;
  for (int it = 0; it < 5000; ++it) {
    Sh1Rgb s = randomRadiance(rng);
    glm::vec3 n(0.0f, 1.0f, 0.0f);
    LightmapEncodeFlags flags;
    DecodedLightmapTexel d = decodeLightmapTexel(encodeLightmapTexel(s, n, maxLuma, 0, &flags), maxLuma);
    if (flags.clippedL0) continue;
    glm::vec3 exact = glm::max(shIrradiance(s, n), glm::vec3(0.0f));
    glm::vec3 got = lightmapIrradiance(d, n);
    // Luma is exact up to quantisation: relative to the luma range.
    double err = std::fabs(luma(got) - luma(exact)) / (3.14159 * maxLuma);
    worst = std::max(worst, err);
  }
  EXPECT_LT(worst, 0.02);  // a few LSBs of the (pi x range) irradiance scale
}

TEST(LightmapCodec, BlackGivesNeutralChromaAndZeroOutputNeverNaN) {
  Sh1Rgb black;
  LightmapTexel8 t = encodeLightmapTexel(black, glm::vec3(0, 0, 1), 1.0f, 128);
  EXPECT_EQ(t.a[0], 0);
  EXPECT_EQ(t.b[0], 85);  // 1/3
  EXPECT_EQ(t.b[1], 85);
  DecodedLightmapTexel d = decodeLightmapTexel(t, 1.0f);
  glm::vec3 e = lightmapIrradiance(d, glm::vec3(0, 0, 1));
  for (int k = 0; k < 3; ++k) {
    EXPECT_TRUE(std::isfinite(d.chromaRgb[k]));
    EXPECT_EQ(e[k], 0.0f);
  }
  EXPECT_NEAR(luma(d.chromaRgb), 1.0f, 0.01f);
  // Degenerate inputs: zero range, NaN radiance.
  Sh1Rgb nan;
  nan.c[0] = glm::vec3(std::nanf(""));
  LightmapTexel8 tn = encodeLightmapTexel(nan, glm::vec3(0, 1, 0), 0.0f, 0);
  DecodedLightmapTexel dn = decodeLightmapTexel(tn, 0.0f);
  glm::vec3 en = lightmapIrradiance(dn, glm::vec3(0, 1, 0));
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(en[k]));
}

TEST(LightmapCodec, EveryCodeDecodesFinite) {
  // Whatever bytes a page holds, the decode is finite (the shader relies on it too).
  for (int a0 = 0; a0 < 256; a0 += 5)
    for (int r = 0; r < 256; r += 17)
      for (int g = 0; g < 256; g += 17) {
        LightmapTexel8 t;
        t.a = {uint8_t(a0), uint8_t(r), uint8_t(g), uint8_t(255 - r)};
        t.b = {uint8_t(r), uint8_t(g), 0, 255};
        glm::vec3 e = lightmapIrradiance(decodeLightmapTexel(t, 1e5f), glm::vec3(0, 1, 0));
        for (int k = 0; k < 3; ++k) ASSERT_TRUE(std::isfinite(e[k]));
      }
}

TEST(LightmapCodec, BrightEmitterNeitherBreaksTheRangeNorMakesNaN) {
  // 10'000 texels of ordinary bounce light and a handful seeing an emitter 1e5 brighter.
  std::mt19937 rng(7);
  std::vector<Sh1Rgb> texels;
  std::vector<float> l0s;
  for (int i = 0; i < 10000; ++i) {
    Sh1Rgb s = randomRadiance(rng);
    if (i % 2500 == 0) {
      for (auto& c : s.c) c *= 1e5f;
    }
    texels.push_back(s);
    l0s.push_back(luma(s.c[0]));
  }
  float range = glim::cook::chooseLumaRange(l0s);
  EXPECT_LT(range, 100.0f) << "the range must follow the bulk of the data, not the emitter";
  EXPECT_GT(range, 1.0f);
  int clipped = 0;
  for (const auto& s : texels) {
    LightmapEncodeFlags f;
    LightmapTexel8 t = encodeLightmapTexel(s, glm::vec3(0, 1, 0), range, 0, &f);
    clipped += f.clippedL0;
    glm::vec3 e = lightmapIrradiance(decodeLightmapTexel(t, range), glm::vec3(0, 1, 0));
    for (int k = 0; k < 3; ++k) ASSERT_TRUE(std::isfinite(e[k]));
    if (f.clippedL0) {
      EXPECT_EQ(t.a[0], 255);
    }
  }
  EXPECT_GE(clipped, 4);
  EXPECT_LE(clipped, 60);  // ~0.5 % by the percentile choice
}

TEST(LumaRange, IgnoresNonFiniteAndNeverZero) {
  EXPECT_GT(glim::cook::chooseLumaRange({}), 0.0f);
  EXPECT_GT(glim::cook::chooseLumaRange({0.0f, 0.0f}), 0.0f);
  float r = glim::cook::chooseLumaRange({1.0f, std::nanf(""), INFINITY, 2.0f, -3.0f});
  EXPECT_TRUE(std::isfinite(r));
  EXPECT_GE(r, 2.0f);
}

}  // namespace
