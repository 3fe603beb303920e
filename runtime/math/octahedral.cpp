#include "runtime/math/octahedral.h"

#include <cmath>

#include "runtime/math/unorm.h"

namespace glim::math {

namespace {
float signNotZero(float v) { return v >= 0.0f ? 1.0f : -1.0f; }
}  // namespace

glm::vec2 octEncode(const glm::vec3& v) {
  const float l1 = std::fabs(v.x) + std::fabs(v.y) + std::fabs(v.z);
  if (!(l1 > 0.0f)) return glm::vec2(0.0f);  // zero or NaN: any direction is as good as another
  glm::vec2 p(v.x / l1, v.y / l1);
  if (v.z < 0.0f) {
    // Fold the lower hemisphere over the diagonals.
    p = glm::vec2((1.0f - std::fabs(p.y)) * signNotZero(p.x), (1.0f - std::fabs(p.x)) * signNotZero(p.y));
  }
  return p;
}

glm::vec3 octDecode(const glm::vec2& e) {
  glm::vec3 v(e.x, e.y, 1.0f - std::fabs(e.x) - std::fabs(e.y));
  if (v.z < 0.0f) {
    v.x = (1.0f - std::fabs(e.y)) * signNotZero(e.x);
    v.y = (1.0f - std::fabs(e.x)) * signNotZero(e.y);
  }
  return glm::normalize(v);
}

OctSnorm16 encodeOctSnorm16(const glm::vec3& v) {
  const glm::vec2 p = octEncode(v);
  const glm::vec3 n = glm::length(v) > 0.0f ? glm::normalize(v) : glm::vec3(0.0f, 0.0f, 1.0f);
  const float fx = std::floor(std::clamp(p.x, -1.0f, 1.0f) * 32767.0f);
  const float fy = std::floor(std::clamp(p.y, -1.0f, 1.0f) * 32767.0f);
  OctSnorm16 best;
  float bestDot = -2.0f;
  for (int dy = 0; dy < 2; ++dy) {
    for (int dx = 0; dx < 2; ++dx) {
      const float qx = std::clamp(fx + static_cast<float>(dx), -32767.0f, 32767.0f);
      const float qy = std::clamp(fy + static_cast<float>(dy), -32767.0f, 32767.0f);
      OctSnorm16 q{static_cast<int16_t>(qx), static_cast<int16_t>(qy)};
      const float d = glm::dot(decodeOctSnorm16(q), n);
      if (d > bestDot) { bestDot = d; best = q; }
    }
  }
  return best;
}

glm::vec3 decodeOctSnorm16(OctSnorm16 q) {
  return octDecode(glm::vec2(decodeSnorm16(q.x), decodeSnorm16(q.y)));
}

}  // namespace glim::math
