// Lightmap texel storage: SH L1 luma + average chroma in two RGBA8 texels, as
// docs/lightmap-encoding.md describes.
//   page A = (L0, L1x/L0, L1y/L0, L1z/L0)   page B = (chroma r, chroma g, DF shadow, reserved)
// L0 is clamped to the level's luma range [0, maxLuma] and stored with a square-root
// curve (more codes in the dark, where bounce-only areas live); L1 is stored relative to
// L0 inside the sqrt(3) bound, so it costs no range of its own. One header for the
// cooker, the runtime CPU path and the tests; the GLSL decode mirrors decodeLightmapTexel.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "runtime/math/color.h"
#include "runtime/math/sh.h"
#include "runtime/math/unorm.h"

namespace glim::math {

struct LightmapTexel8 {
  std::array<uint8_t, 4> a{0, 128, 128, 128};
  std::array<uint8_t, 4> b{85, 85, 255, 255};
};

struct LightmapEncodeFlags {
  bool clippedL0 = false;  // L0 luma above maxLuma
  bool clippedL1 = false;  // |L1_i / L0| above sqrt(3) (only from non-physical input)
};

// Encode accumulated incoming radiance `sh` at a texel whose mesh normal is `normal`.
// maxLuma must be > 0 (the cooker guarantees it; a non-positive value is treated as tiny).
inline LightmapTexel8 encodeLightmapTexel(const Sh1Rgb& sh, const glm::vec3& normal, float maxLuma,
                                          uint8_t shadowDf, LightmapEncodeFlags* flags = nullptr) {
  const float range = maxLuma > 1e-20f ? maxLuma : 1e-20f;
  LightmapEncodeFlags f;
  LightmapTexel8 t;

  float l0 = luma(sh.c[0]);
  glm::vec3 l1(luma(sh.c[3]), luma(sh.c[1]), luma(sh.c[2]));  // (x, y, z)
  if (!std::isfinite(l0) || l0 < 0.0f) l0 = 0.0f;
  if (l0 > range) f.clippedL0 = true;
  float l0n = std::min(l0 / range, 1.0f);
  t.a[0] = encodeUnorm8(std::sqrt(l0n));

  glm::vec3 ratio(0.0f);
  if (l0 > 0.0f) ratio = l1 / l0;
  const float bound = float(kShL1Bound);
  for (int i = 0; i < 3; ++i) {
    float r = std::isfinite(ratio[i]) ? ratio[i] : 0.0f;
    if (std::fabs(r) > bound * (1.0f + 1e-5f)) f.clippedL1 = true;
    r = std::clamp(r, -bound, bound);
    t.a[1 + i] = encodeUnorm8(r / bound * 0.5f + 0.5f);
  }

  // Average chroma: colour of the irradiance along the mesh normal; where that is
  // (nearly) black, the colour of the mean radiance L0.
  glm::vec3 e = glm::max(shIrradiance(sh, normal), glm::vec3(0.0f));
  glm::vec3 colourSource = luma(e) > 1e-6f * std::max(l0, 1e-30f) ? e : glm::max(sh.c[0], glm::vec3(0.0f));
  glm::vec2 chroma = chromaticity(colourSource);
  t.b[0] = encodeUnorm8(chroma.x);
  t.b[1] = encodeUnorm8(chroma.y);
  t.b[2] = shadowDf;
  t.b[3] = 255;
  if (flags) *flags = f;
  return t;
}

struct DecodedLightmapTexel {
  Sh1 luma;            // SH L1 of incoming luma radiance
  glm::vec3 chromaRgb; // colour with luma 1
  float shadowDf;      // distance-field value, 0.5 = shadow edge
};

// The decode of filtered texture values in [0, 1] (what texture2D returns from the two
// pages: the GPU filters first, decodes after); decodeLightmapTexel is this on one texel.
inline DecodedLightmapTexel decodeFilteredLightmapTexel(const glm::vec4& a, const glm::vec4& b, float maxLuma) {
  DecodedLightmapTexel d;
  float q = a[0];
  float l0 = q * q * maxLuma;
  const float bound = float(kShL1Bound);
  glm::vec3 ratio;
  for (int i = 0; i < 3; ++i) ratio[i] = (a[1 + i] * 2.0f - 1.0f) * bound;
  glm::vec3 l1 = ratio * l0;
  d.luma.c = {l0, l1.y, l1.z, l1.x};
  d.chromaRgb = chromaToUnitLumaRgb(glm::vec2(b[0], b[1]));
  d.shadowDf = b[2];
  return d;
}

inline DecodedLightmapTexel decodeLightmapTexel(const LightmapTexel8& t, float maxLuma) {
  glm::vec4 a, b;
  for (int i = 0; i < 4; ++i) {
    a[i] = decodeUnorm8(t.a[size_t(i)]);
    b[i] = decodeUnorm8(t.b[size_t(i)]);
  }
  return decodeFilteredLightmapTexel(a, b, maxLuma);
}

// RGB irradiance at a shading normal n (unit) from a decoded texel: what the shader computes.
inline glm::vec3 lightmapIrradiance(const DecodedLightmapTexel& d, const glm::vec3& n) {
  return std::max(shIrradiance(d.luma, n), 0.0f) * d.chromaRgb;
}

}  // namespace glim::math
