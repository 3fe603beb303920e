// runtime/math/static_shadow.h: DF encoding, the smoothstep reconstruction, the bilinear filter.
#include <gtest/gtest.h>

#include "runtime/math/static_shadow.h"

namespace {

using namespace glim::math;

TEST(StaticShadowMath, DistanceEncodingRoundTripsAndSaturates) {
  EXPECT_FLOAT_EQ(encodeShadowDistance(0.0f, 0.25f), 0.5f);
  EXPECT_FLOAT_EQ(encodeShadowDistance(0.25f, 0.25f), 1.0f);
  EXPECT_FLOAT_EQ(encodeShadowDistance(-0.25f, 0.25f), 0.0f);
  EXPECT_FLOAT_EQ(encodeShadowDistance(3.0f, 0.25f), 1.0f);
  EXPECT_FLOAT_EQ(encodeShadowDistance(-3.0f, 0.25f), 0.0f);
  for (float d = -0.24f; d < 0.24f; d += 0.01f) {
    const float back = decodeShadowDistance(dequantiseShadowDf(quantiseShadowDf(encodeShadowDistance(d, 0.25f))), 0.25f);
    EXPECT_NEAR(back, d, 0.25f / 255.0f + 1e-6f) << d;
  }
  EXPECT_EQ(quantiseShadowDf(-1.0f), 0);
  EXPECT_EQ(quantiseShadowDf(2.0f), 255);
}

TEST(StaticShadowMath, VisibilityIsAStepOrASmoothstepAroundTheEdge) {
  EXPECT_EQ(staticShadowVisibility(0.49f, 0.0f), 0.0f);
  EXPECT_EQ(staticShadowVisibility(0.5f, 0.0f), 1.0f);
  EXPECT_FLOAT_EQ(staticShadowVisibility(0.5f, 0.1f), 0.5f);
  EXPECT_EQ(staticShadowVisibility(0.4f, 0.1f), 0.0f);
  EXPECT_EQ(staticShadowVisibility(0.6f, 0.1f), 1.0f);
  float last = 0.0f;
  for (float v = 0.35f; v <= 0.65f; v += 0.01f) {
    const float s = staticShadowVisibility(v, 0.1f);
    EXPECT_GE(s, last);
    last = s;
  }
}

TEST(StaticShadowMath, BilinearFilterMatchesTheSampler) {
  // 2 × 2 single-channel page: 0 255 / 255 255.
  const uint8_t page[4] = {0, 255, 255, 255};
  EXPECT_FLOAT_EQ(sampleShadowDfBilinear(page, 2, 1, 0, 0.25f, 0.25f), 0.0f);
  EXPECT_FLOAT_EQ(sampleShadowDfBilinear(page, 2, 1, 0, 0.5f, 0.5f), 0.75f);
  EXPECT_FLOAT_EQ(sampleShadowDfBilinear(page, 2, 1, 0, 0.0f, 0.0f), 0.0f) << "clamp to edge";
  EXPECT_FLOAT_EQ(sampleShadowDfBilinear(page, 2, 1, 0, 0.5f, 0.25f), 0.5f);
  // RGBA stride, channel 2 (the lightmap's image1.b).
  const uint8_t rgba[16] = {9, 9, 0, 9, 9, 9, 255, 9, 9, 9, 255, 9, 9, 9, 255, 9};
  EXPECT_FLOAT_EQ(sampleShadowDfBilinear(rgba, 2, 4, 2, 0.5f, 0.5f), 0.75f);
}

}  // namespace
