#include "runtime/render/exposure.h"

#include <algorithm>

#include "runtime/math/color.h"

namespace glim::render {

float skyIrradianceLuma(const format::Environment& e) {
  if (e.size == 0 || e.levelCount == 0) return 1.0f;
  double sum = 0.0;
  const size_t texels = size_t(e.size) * size_t(e.size);
  const size_t base = texels * size_t(e.levelCount - 1) * 4;
  for (size_t i = 0; i < texels; ++i) {
    const uint8_t* px = &e.rgba[base + i * 4];
    glm::vec3 c = glm::vec3(px[0], px[1], px[2]) / 255.0f * (float(px[3]) / 255.0f * e.rgbmRange);
    sum += math::luma(c);
  }
  return float(3.14159265 * sum / double(texels));
}

float autoExposure(bool sun, const glm::vec3& sunRadiance, float skyLuma, float lumaMax) {
  // About 0.8 after the curve: highlights keep some room, mid-tones stay mid.
  float white = sun ? math::luma(sunRadiance) : 0.0f;
  white += skyLuma > 0.0f ? skyLuma : 0.0f;
  if (!(white > 0.0f)) white = std::max(lumaMax * 3.14159265f, 1e-3f);
  return 3.14159265f / white;
}

}  // namespace glim::render
