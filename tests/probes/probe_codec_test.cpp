// Probe payload round trip: error bounds, black and 1e5-bright probes, flags.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "runtime/math/probe_codec.h"

namespace {

using namespace glim::math;
constexpr float kPi = 3.14159265358979f;
const float kSmallestNormal = std::ldexp(1.0f, -14);  // below it halves are subnormal: absolute error

// A physically possible probe: luma SH with |L1| <= sqrt(3) L0, one colour for all coefficients.
Sh1Rgb randomProbe(std::mt19937& rng, float maxL0, glm::vec3* colourOut = nullptr) {
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  const float l0 = maxL0 * std::pow(u(rng), 4.0f);  // many dark probes, as a level has
  glm::vec3 dir(u(rng) * 2 - 1, u(rng) * 2 - 1, u(rng) * 2 - 1);
  if (glm::length(dir) < 1e-3f) dir = glm::vec3(0, 1, 0);
  const glm::vec3 l1 = glm::normalize(dir) * (u(rng) * float(kShL1Bound) * l0);
  const glm::vec3 colour = glm::vec3(0.02f) + glm::vec3(u(rng), u(rng), u(rng));
  const glm::vec3 unit = colour / luma(colour);
  if (colourOut) *colourOut = unit;
  Sh1Rgb s;
  s.c = {l0 * unit, l1.y * unit, l1.z * unit, l1.x * unit};
  return s;
}

bool finite(const Sh1Rgb& s) {
  for (const glm::vec3& c : s.c)
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(c[k])) return false;
  return true;
}

TEST(ProbeCodec, PayloadIsSixteenBytes) { EXPECT_EQ(sizeof(glim::format::ProbePayload), 16u); }

// Measures the round-trip error over random probes, prints it (docs/probes.md quotes
// it) and holds it to the bounds the encoding promises.
TEST(ProbeCodec, RoundTripErrorBounds) {
  std::mt19937 rng(7);
  double maxLumaRel = 0.0, maxLumaAbsDark = 0.0, maxRgbRel = 0.0, maxIrradianceRel = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const Sh1Rgb sh = randomProbe(rng, 1000.0f);
    ProbeEncodeFlags f;
    const DecodedProbe d = decodeProbe(encodeProbe(sh, 1.0f, true, &f));
    ASSERT_FALSE(f.clipped);
    const Sh1Rgb back = probeRgb(d);
    ASSERT_TRUE(finite(back));
    for (int k = 0; k < 4; ++k) {
      const float want = luma(sh.c[size_t(k)]);
      const float err = std::fabs(d.luma.c[size_t(k)] - want);
      if (std::fabs(want) >= kSmallestNormal) {
        maxLumaRel = std::max(maxLumaRel, double(err / std::fabs(want)));
      } else {
        maxLumaAbsDark = std::max(maxLumaAbsDark, double(err));
      }
      // Per channel, relative to the coefficient's largest channel: half rounding plus the unorm16 chroma.
      const glm::vec3 w = sh.c[size_t(k)];
      const float big = std::max({std::fabs(w.r), std::fabs(w.g), std::fabs(w.b)});
      for (int c = 0; c < 3; ++c)
        if (std::fabs(want) >= kSmallestNormal)
          maxRgbRel = std::max(maxRgbRel, double(std::fabs(back.c[size_t(k)][c] - w[c]) / big));
    }
    // What the renderer sees: irradiance luma along a few normals, relative to E's scale (L0).
    const float l0 = luma(sh.c[0]);
    if (l0 >= kSmallestNormal)
      for (const glm::vec3 nrm : {glm::vec3(0, 1, 0), glm::vec3(1, 0, 0), glm::normalize(glm::vec3(-1, 2, 3))}) {
        const float e0 = luma(shIrradiance(sh, nrm)), e1 = luma(shIrradiance(back, nrm));
        maxIrradianceRel = std::max(maxIrradianceRel, double(std::fabs(e1 - e0) / l0));
      }
  }
  std::printf("probe codec over %d random probes (L0 luma up to 1000):\n", n);
  std::printf("  luma coefficient, relative (|x| >= 2^-14): %.3g (bound 2^-11 = %.3g)\n", maxLumaRel, 1.0 / 2048);
  std::printf("  luma coefficient, absolute (|x| < 6.2e-5):  %.3g (bound 2^-25 = %.3g)\n", maxLumaAbsDark, std::ldexp(1.0, -25));
  std::printf("  RGB channel / largest channel:             %.3g\n", maxRgbRel);
  std::printf("  irradiance luma error / L0:                 %.3g\n", maxIrradianceRel);
  EXPECT_LE(maxLumaRel, 1.0 / 2048.0 * 1.0001);
  EXPECT_LE(maxLumaAbsDark, std::ldexp(1.0, -25) * 1.0001);
  EXPECT_LE(maxRgbRel, 2e-3);
  EXPECT_LE(maxIrradianceRel, 3.0 / 2048.0);
}

TEST(ProbeCodec, BlackProbeDecodesToFiniteBlack) {
  ProbeEncodeFlags f;
  const auto p = encodeProbe(Sh1Rgb{}, 0.0f, true, &f);
  EXPECT_FALSE(f.clipped);
  EXPECT_FALSE(f.nonFinite);
  const DecodedProbe d = decodeProbe(p);
  const Sh1Rgb rgb = probeRgb(d);
  ASSERT_TRUE(finite(rgb));
  for (const glm::vec3& c : rgb.c) EXPECT_EQ(c, glm::vec3(0.0f));
  EXPECT_TRUE(std::isfinite(d.chromaRgb.r) && std::isfinite(d.chromaRgb.g) && std::isfinite(d.chromaRgb.b));
  EXPECT_EQ(d.shadow, 0.0f);
}

TEST(ProbeCodec, VeryBrightProbeClampsToTheHalfRangeKeepingItsDirection) {
  // A uniform 1e5 sky plus a 1e5 sun-like lobe from +x: L0 luma ~ 3.5e5, beyond 65504.
  const float L = 1e5f;
  Sh1Rgb sh;
  sh.c[0] = glm::vec3(4.0f * kPi * float(kShY0) * L);
  sh.c[3] = glm::vec3(0.5f * float(kShL1Bound) * 4.0f * kPi * float(kShY0) * L);
  ProbeEncodeFlags f;
  const DecodedProbe d = decodeProbe(encodeProbe(sh, 1.0f, true, &f));
  EXPECT_TRUE(f.clipped);
  EXPECT_FALSE(f.nonFinite);
  const Sh1Rgb rgb = probeRgb(d);
  ASSERT_TRUE(finite(rgb));
  EXPECT_EQ(d.luma.c[0], kProbeHalfMax);  // the largest coefficient hits the top
  EXPECT_NEAR(d.luma.c[3] / d.luma.c[0], sh.c[3].g / sh.c[0].g, 1e-3);
  EXPECT_EQ(d.luma.c[1], 0.0f);
  EXPECT_EQ(d.luma.c[2], 0.0f);
}

TEST(ProbeCodec, NonFiniteInputIsStoredAsBlack) {
  for (float bad : {std::nanf(""), INFINITY, -INFINITY}) {
    Sh1Rgb sh;
    sh.c[0] = glm::vec3(1.0f);
    sh.c[2] = glm::vec3(bad, 0.0f, 0.0f);
    ProbeEncodeFlags f;
    const DecodedProbe d = decodeProbe(encodeProbe(sh, bad, true, &f));
    EXPECT_TRUE(f.nonFinite);
    ASSERT_TRUE(finite(probeRgb(d)));
    for (float c : d.luma.c) EXPECT_EQ(c, 0.0f);
    EXPECT_EQ(d.shadow, 1.0f);  // a broken sun test counts as lit: nothing to darken with
  }
}

TEST(ProbeCodec, NegativeMeanRadianceIsBlack) {
  Sh1Rgb sh;
  sh.c[0] = glm::vec3(-1.0f);
  sh.c[1] = glm::vec3(0.5f);
  const DecodedProbe d = decodeProbe(encodeProbe(sh, 1.0f, true));
  for (float c : d.luma.c) EXPECT_EQ(c, 0.0f);
}

TEST(ProbeCodec, ShadowAndValidityBytes) {
  Sh1Rgb sh;
  sh.c[0] = glm::vec3(1.0f);
  EXPECT_EQ(encodeProbe(sh, 0.0f, true).shadow, 0);
  EXPECT_EQ(encodeProbe(sh, 1.0f, true).shadow, 255);
  EXPECT_EQ(encodeProbe(sh, 0.5f, true).shadow, 128);
  EXPECT_EQ(encodeProbe(sh, 7.0f, true).shadow, 255);
  const auto valid = encodeProbe(sh, 1.0f, true), invalid = encodeProbe(sh, 1.0f, false);
  EXPECT_EQ(valid.reserved[0], 0);
  EXPECT_EQ(invalid.reserved[0], kProbeInvalidFlag);
  for (const auto& p : {valid, invalid}) {
    EXPECT_EQ(p.reserved[1], 0);
    EXPECT_EQ(p.reserved[2], 0);
  }
  EXPECT_TRUE(decodeProbe(valid).valid);
  EXPECT_FALSE(decodeProbe(invalid).valid);
  // A zeroed payload (a writer that knows nothing of the flag) reads as valid.
  EXPECT_TRUE(probeValid(glim::format::ProbePayload{}));
}

TEST(ProbeCodec, CorruptHalvesInAFileDecodeToFiniteValues) {
  glim::format::ProbePayload p;
  p.shLuma[0] = 0x7C00;  // +inf
  p.shLuma[1] = 0x7E00;  // NaN
  p.shLuma[2] = 0xFC00;  // -inf
  p.chroma[0] = p.chroma[1] = 65535;  // r + g = 2: outside the chromaticity triangle
  const Sh1Rgb rgb = probeRgb(decodeProbe(p));
  EXPECT_TRUE(finite(rgb));
}

TEST(ProbeCodec, ChromaIsTheColourOfL0) {
  // Red light from +x, blue from -x: one colour per probe keeps the mean (documented loss).
  Sh1Rgb sh;
  sh.c[0] = glm::vec3(1.0f, 0.0f, 1.0f);
  sh.c[3] = glm::vec3(0.8f, 0.0f, -0.8f);
  const DecodedProbe d = decodeProbe(encodeProbe(sh, 1.0f, true));
  const glm::vec3 want = sh.c[0] / luma(sh.c[0]);
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(d.chromaRgb[c], want[c], 1e-3f);
  EXPECT_NEAR(d.luma.c[0], luma(sh.c[0]), 1e-3f);
  EXPECT_NEAR(d.luma.c[3], luma(sh.c[3]), 1e-3f);
}

}  // namespace
