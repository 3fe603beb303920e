// Capture points spread over a primitive's triangles (uniform over each picked triangle, the
// triangles picked uniformly), normals from the triangles: the points the capture benchmarks trace.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "cooker/capture/radiance_capture.h"
#include "cooker/import/scene.h"

namespace glim::test {

inline std::vector<cook::CapturePoint> surfacePoints(const cook::Primitive& p, size_t count, uint32_t seed = 9) {
  std::vector<cook::CapturePoint> pts;
  if (p.indices.size() < 3) return pts;
  std::mt19937 rng(seed);
  std::uniform_int_distribution<size_t> tri(0, p.indices.size() / 3 - 1);
  std::uniform_real_distribution<float> u(0.0f, 1.0f);
  size_t tries = 0;
  while (pts.size() < count && tries++ < 64 * count + 64) {
    const size_t t = tri(rng);
    const glm::vec3 a = p.positions[p.indices[t * 3]], b = p.positions[p.indices[t * 3 + 1]], c = p.positions[p.indices[t * 3 + 2]];
    const glm::vec3 n = glm::cross(b - a, c - a);
    if (glm::length(n) <= 0.0f) continue;
    float r1 = u(rng), r2 = u(rng);
    if (r1 + r2 > 1.0f) {
      r1 = 1.0f - r1;
      r2 = 1.0f - r2;
    }
    pts.push_back({a + r1 * (b - a) + r2 * (c - a), glm::normalize(n), false});
  }
  return pts;
}

}  // namespace glim::test
