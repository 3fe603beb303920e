// Distance-field static shadow (docs/static-shadow.md): the 8-bit value in the
// lightmap's spare channel is 0.5 + 0.5 · clamp(d / halfWidth, −1, 1), d the signed
// distance (metres, lit > 0) from the texel to the nearest lit/shadow boundary inside
// its DF square. The runtime thresholds the bilinearly filtered value around 0.5.
// One header for the cooker, the runtime's CPU path and the tests; the GLSL mirrors it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace glim::math {

constexpr float kStaticShadowEdge = 0.5f;  // the DF value on the lit/shadow boundary

// Signed distance (lit > 0) → normalised DF value in [0, 1].
inline float encodeShadowDistance(float signedDistance, float halfWidth) {
  float t = std::clamp(signedDistance / halfWidth, -1.0f, 1.0f);
  return kStaticShadowEdge + 0.5f * t;
}

// Normalised DF value → 8 bits, rounded to nearest.
inline uint8_t quantiseShadowDf(float value) {
  return uint8_t(std::lround(std::clamp(value, 0.0f, 1.0f) * 255.0f));
}

inline float dequantiseShadowDf(uint8_t v) { return float(v) * (1.0f / 255.0f); }

// Inverse of encodeShadowDistance inside the square (|d| < halfWidth).
inline float decodeShadowDistance(float value, float halfWidth) {
  return (value - kStaticShadowEdge) * 2.0f * halfWidth;
}

// Visibility from the filtered DF value: smoothstep(0.5 − s, 0.5 + s, v); s = 0 is a hard step
// (v ≥ 0.5 lit). s is in DF units: s = 0.5 · w / halfWidth gives a penumbra of ±w metres.
inline float staticShadowVisibility(float value, float softness) {
  if (softness <= 0.0f) return value >= kStaticShadowEdge ? 1.0f : 0.0f;
  float t = std::clamp((value - (kStaticShadowEdge - softness)) / (2.0f * softness), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// GL-style bilinear filtering of one 8-bit channel (texel centres at (i + 0.5) / size,
// clamp to edge), as the sampler does: `page` is size × size, row-major, `stride` bytes
// per texel, `channel` the byte read. (u, v) are page UV in [0, 1].
inline float sampleShadowDfBilinear(const uint8_t* page, int size, int stride, int channel, float u, float v) {
  float x = u * float(size) - 0.5f, y = v * float(size) - 0.5f;
  float fx = std::floor(x), fy = std::floor(y);
  float ax = x - fx, ay = y - fy;
  auto at = [&](int ix, int iy) {
    ix = std::clamp(ix, 0, size - 1);
    iy = std::clamp(iy, 0, size - 1);
    return dequantiseShadowDf(page[(size_t(iy) * size_t(size) + size_t(ix)) * size_t(stride) + size_t(channel)]);
  };
  int x0 = int(fx), y0 = int(fy);
  float top = at(x0, y0) * (1.0f - ax) + at(x0 + 1, y0) * ax;
  float bottom = at(x0, y0 + 1) * (1.0f - ax) + at(x0 + 1, y0 + 1) * ax;
  return top * (1.0f - ay) + bottom * ay;
}

}  // namespace glim::math
