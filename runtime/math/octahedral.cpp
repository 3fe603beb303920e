#include "runtime/math/octahedral.h"

#include <algorithm>
#include <cmath>

#include "runtime/math/unorm.h"

namespace glim::math {

namespace {
float signNotZero(float v) { return v >= 0.0f ? 1.0f : -1.0f; }

glm::dvec3 octDecodeDouble(double ex, double ey) {
  glm::dvec3 v(ex, ey, 1.0 - std::fabs(ex) - std::fabs(ey));
  if (v.z < 0.0) {
    v.x = (1.0 - std::fabs(ey)) * (ex >= 0.0 ? 1.0 : -1.0);
    v.y = (1.0 - std::fabs(ex)) * (ey >= 0.0 ? 1.0 : -1.0);
  }
  return glm::normalize(v);
}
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
  const glm::dvec3 n = glm::length(v) > 0.0f ? glm::normalize(glm::dvec3(v)) : glm::dvec3(0.0, 0.0, 1.0);
  const double fx = std::floor(std::clamp(static_cast<double>(p.x), -1.0, 1.0) * 32767.0);
  const double fy = std::floor(std::clamp(static_cast<double>(p.y), -1.0, 1.0) * 32767.0);
  OctSnorm16 best;
  double bestDistance = 1e9;
  for (int dy = 0; dy < 2; ++dy) {
    for (int dx = 0; dx < 2; ++dx) {
      const double qx = std::clamp(fx + dx, -32767.0, 32767.0);
      const double qy = std::clamp(fy + dy, -32767.0, 32767.0);
      // Judge the candidates in double: their float dot products with n all round to 1.
      const glm::dvec3 d = octDecodeDouble(qx / 32767.0, qy / 32767.0);
      const double distance = glm::length(d - n);
      if (distance < bestDistance) {
        bestDistance = distance;
        best = OctSnorm16{static_cast<int16_t>(qx), static_cast<int16_t>(qy)};
      }
    }
  }
  return best;
}

glm::vec3 decodeOctSnorm16(OctSnorm16 q) {
  return octDecode(glm::vec2(decodeSnorm16(q.x), decodeSnorm16(q.y)));
}

}  // namespace glim::math
