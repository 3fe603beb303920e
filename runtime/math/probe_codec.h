// Irradiance-volume probe storage: one format::ProbePayload (16 bytes) per probe,
// laid out byte by byte in docs/probes.md.
//   shLuma[4]   SH L1 luma L0..L3 of the incoming radiance, IEEE halves, absolute
//   chroma[2]   chromaticity (r, g) of L0 — the probe's mean incoming colour — unorm16
//   shadow      static sun visibility, unorm8 (255 = lit, 0 = in the static shadow)
//   reserved[0] bit 0 set = invalid probe (inside geometry); reserved[1..2] stay zero
// Mirrors the lightmap codec (luma SH + one chroma) except that a probe has no
// normal, so its colour is that of L0, which is black only when the probe is.
// One header for the cooker, the runtime's CPU sampling and the tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <glm/glm.hpp>

#include "runtime/format/level.h"
#include "runtime/math/color.h"
#include "runtime/math/half_float.h"
#include "runtime/math/sh.h"
#include "runtime/math/unorm.h"

namespace glim::math {

constexpr float kProbeHalfMax = 65504.0f;     // largest finite half
constexpr uint8_t kProbeInvalidFlag = 0x01u;  // in reserved[0]

struct ProbeEncodeFlags {
  bool clipped = false;    // a luma coefficient above 65504: all four scaled down together
  bool nonFinite = false;  // NaN/Inf in the input, stored as black
};

// Encode a probe's incoming radiance `sh`, its sun visibility `shadow` in [0, 1] and
// whether it is valid. Never produces a NaN or Inf half.
inline format::ProbePayload encodeProbe(const Sh1Rgb& sh, float shadow, bool valid,
                                        ProbeEncodeFlags* flags = nullptr) {
  ProbeEncodeFlags f;
  float l[4];
  for (int i = 0; i < 4; ++i) {
    l[i] = luma(sh.c[size_t(i)]);
    if (!std::isfinite(l[i])) f.nonFinite = true;
  }
  glm::vec3 colour = sh.c[0];
  if (f.nonFinite || !(l[0] > 0.0f)) {
    // Black, negative (non-physical) or broken mean radiance: nothing to keep.
    for (float& v : l) v = 0.0f;
    colour = glm::vec3(0.0f);
  }
  // Scale the four together so the direction of the linear band survives the clamp.
  float largest = 0.0f;
  for (float v : l) largest = std::max(largest, std::fabs(v));
  if (largest > kProbeHalfMax) {
    f.clipped = true;
    const float s = kProbeHalfMax / largest;
    for (float& v : l) v = std::clamp(v * s, -kProbeHalfMax, kProbeHalfMax);
  }

  format::ProbePayload p;
  for (int i = 0; i < 4; ++i) p.shLuma[i] = floatToHalf(l[i]);
  const glm::vec2 rg = chromaticity(colour);
  p.chroma[0] = encodeUnorm16(rg.x);
  p.chroma[1] = encodeUnorm16(rg.y);
  p.shadow = encodeUnorm8(std::isfinite(shadow) ? shadow : 1.0f);
  p.reserved[0] = valid ? 0u : kProbeInvalidFlag;
  if (flags) *flags = f;
  return p;
}

struct DecodedProbe {
  Sh1 luma;             // SH L1 of incoming luma radiance
  glm::vec3 chromaRgb;  // colour scaled to luma 1
  float shadow = 1.0f;  // sun visibility in [0, 1]
  bool valid = true;
};

inline bool probeValid(const format::ProbePayload& p) { return (p.reserved[0] & kProbeInvalidFlag) == 0; }

// A payload read from a file is not range-checked by the reader: a NaN/Inf half decodes to 0.
inline DecodedProbe decodeProbe(const format::ProbePayload& p) {
  DecodedProbe d;
  for (int i = 0; i < 4; ++i) {
    const float v = halfToFloat(p.shLuma[i]);
    d.luma.c[size_t(i)] = std::isfinite(v) ? v : 0.0f;
  }
  d.chromaRgb = chromaToUnitLumaRgb(glm::vec2(decodeUnorm16(p.chroma[0]), decodeUnorm16(p.chroma[1])));
  d.shadow = decodeUnorm8(p.shadow);
  d.valid = probeValid(p);
  return d;
}

// RGB SH of a decoded probe: every coefficient carries the one stored colour.
inline Sh1Rgb probeRgb(const DecodedProbe& d) {
  Sh1Rgb s;
  for (int i = 0; i < 4; ++i) s.c[size_t(i)] = d.luma.c[size_t(i)] * d.chromaRgb;
  return s;
}

}  // namespace glim::math
