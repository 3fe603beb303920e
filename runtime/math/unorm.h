// Fixed-point quantisation of [0,1] (unorm) and [-1,1] (snorm) values, with the
// GL conversion rules (ES 3.0 §2.3.5.1) so the GPU's decode matches ours exactly.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace glim::math {

// Round-to-nearest; out-of-range input is clamped (NaN becomes 0).
inline uint16_t encodeUnorm16(float v) {
  if (!(v > 0.0f)) return 0;
  if (v >= 1.0f) return 65535;
  return static_cast<uint16_t>(std::lround(v * 65535.0f));
}
inline float decodeUnorm16(uint16_t q) { return static_cast<float>(q) / 65535.0f; }

inline uint8_t encodeUnorm8(float v) {
  if (!(v > 0.0f)) return 0;
  if (v >= 1.0f) return 255;
  return static_cast<uint8_t>(std::lround(v * 255.0f));
}
inline float decodeUnorm8(uint8_t q) { return static_cast<float>(q) / 255.0f; }

// snorm uses the symmetric range [-32767, 32767]; -32768 decodes to -1 too.
inline int16_t encodeSnorm16(float v) {
  if (std::isnan(v)) return 0;
  v = std::clamp(v, -1.0f, 1.0f);
  return static_cast<int16_t>(std::lround(v * 32767.0f));
}
inline float decodeSnorm16(int16_t q) { return std::max(static_cast<float>(q) / 32767.0f, -1.0f); }

// Quantise x within [origin, origin + extent] to unorm16; a zero extent maps everything to 0.
inline uint16_t encodeInRange16(float x, float origin, float extent) {
  return extent > 0.0f ? encodeUnorm16((x - origin) / extent) : 0;
}
inline float decodeInRange16(uint16_t q, float origin, float extent) {
  return origin + decodeUnorm16(q) * extent;
}

// Largest error of encodeInRange16 over the range: half a quantisation step
// (plus float rounding, which the callers' bounds absorb).
inline float rangeError16(float extent) { return extent / 65535.0f * 0.5f; }

}  // namespace glim::math
