// The order in which a capture traces its points: along a Morton (Z-order) curve of their
// positions, so that the points one worker takes in turn lie side by side in the world. Their
// rays then walk the same BVH nodes and hit the same surfaces, whose radiance lookups (a page
// of the radiance field per hit, docs/bake.md "Scaling") stay in cache; in page order,
// consecutive texels of a lightmap row belong to instances metres apart. Only the order of the
// work changes: each point's result is its own (seeded by its index or sample key), so a
// capture returns the same bits in either order.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace glim::cook {

// 10 bits of x, y and z interleaved (x lowest).
inline uint32_t mortonCode3(uint32_t x, uint32_t y, uint32_t z) {
  auto spread = [](uint32_t v) {
    v &= 0x3FFu;
    v = (v | (v << 16)) & 0x030000FFu;
    v = (v | (v << 8)) & 0x0300F00Fu;
    v = (v | (v << 4)) & 0x030C30C3u;
    v = (v | (v << 2)) & 0x09249249u;
    return v;
  };
  return spread(x) | (spread(y) << 1) | (spread(z) << 2);
}

// Indices of `positions` along the Morton curve of their bounding box (1024 cells a side);
// points in one cell keep their index order, so the order is a function of the positions alone.
inline std::vector<uint32_t> mortonOrder(const std::vector<glm::vec3>& positions) {
  const size_t n = positions.size();
  std::vector<uint32_t> order(n);
  if (n == 0) return order;
  glm::vec3 lo(positions[0]), hi(positions[0]);
  for (const glm::vec3& p : positions) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  const glm::vec3 extent = hi - lo;
  const float side = std::max({extent.x, extent.y, extent.z});
  const float scale = side > 0.0f ? 1023.0f / side : 0.0f;  // one scale for every axis: cells stay cubes
  std::vector<uint64_t> keys(n);
  for (size_t i = 0; i < n; ++i) {
    const glm::vec3 q = glm::clamp((positions[i] - lo) * scale, glm::vec3(0.0f), glm::vec3(1023.0f));
    if (!(q.x == q.x && q.y == q.y && q.z == q.z)) {  // NaN position: last, in index order
      keys[i] = (uint64_t(0xFFFFFFFFu) << 32) | uint64_t(i);
      continue;
    }
    keys[i] = (uint64_t(mortonCode3(uint32_t(q.x), uint32_t(q.y), uint32_t(q.z))) << 32) | uint64_t(i);
  }
  std::sort(keys.begin(), keys.end());
  for (size_t i = 0; i < n; ++i) order[i] = uint32_t(keys[i] & 0xFFFFFFFFu);
  return order;
}

}  // namespace glim::cook
