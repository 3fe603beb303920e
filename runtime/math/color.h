// Linear-light colour helpers: Rec.709 luma and luma-normalised chromaticity,
// as the lightmap storage uses them (docs/lightmap-encoding.md).
#pragma once

#include <glm/glm.hpp>

namespace glim::math {

constexpr float kLumaR = 0.2126f;
constexpr float kLumaG = 0.7152f;
constexpr float kLumaB = 0.0722f;

inline float luma(const glm::vec3& rgb) { return kLumaR * rgb.r + kLumaG * rgb.g + kLumaB * rgb.b; }

// Chromaticity (r, g) = (R, G) / (R + G + B), both in [0, 1] for non-negative input.
// Black or negative sums give the neutral (1/3, 1/3): no NaN, ever.
inline glm::vec2 chromaticity(const glm::vec3& rgb) {
  glm::vec3 c = glm::max(rgb, glm::vec3(0.0f));
  float sum = c.r + c.g + c.b;
  if (!(sum > 1e-30f)) return glm::vec2(1.0f / 3.0f);
  return glm::vec2(c.r / sum, c.g / sum);
}

// The RGB colour of chromaticity (r, g) scaled to luma 1. The denominator is at
// least kLumaB (pure blue) for chromaticities inside the triangle, so this is finite.
inline glm::vec3 chromaToUnitLumaRgb(const glm::vec2& rg) {
  glm::vec3 c(rg.x, rg.y, glm::max(0.0f, 1.0f - rg.x - rg.y));
  float y = luma(c);
  return c / glm::max(y, kLumaB);
}

}  // namespace glim::math
