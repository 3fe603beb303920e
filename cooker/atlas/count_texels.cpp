#include "cooker/atlas/count_texels.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace glim::cook {

namespace {

// The unit square at (x, y) against triangle t: separating axes, closed (touching counts),
// as cooker/texels/texels.cpp tests its conservative texels.
bool squareOverlapsTriangle(double x, double y, const glm::dvec2 t[3]) {
  const double minX = std::min({t[0].x, t[1].x, t[2].x}), maxX = std::max({t[0].x, t[1].x, t[2].x});
  const double minY = std::min({t[0].y, t[1].y, t[2].y}), maxY = std::max({t[0].y, t[1].y, t[2].y});
  if (maxX < x || minX > x + 1 || maxY < y || minY > y + 1) return false;
  const glm::dvec2 corners[4] = {{x, y}, {x + 1, y}, {x, y + 1}, {x + 1, y + 1}};
  for (int e = 0; e < 3; ++e) {
    const glm::dvec2 edge = t[(e + 1) % 3] - t[e];
    const glm::dvec2 axis(-edge.y, edge.x);
    const double third = glm::dot(axis, t[(e + 2) % 3] - t[e]);
    const double sign = third >= 0 ? 1.0 : -1.0;
    bool allOutside = true;
    for (const auto& c : corners)
      if (sign * glm::dot(axis, c - t[e]) >= 0) {
        allOutside = false;
        break;
      }
    if (allOutside) return false;
  }
  return true;
}

}  // namespace

size_t countAtlasTexels(const Scene& scene, const AtlasLayout& atlas) {
  if (atlas.pageCount <= 0 || atlas.pageSize <= 0) return 0;
  const size_t side = size_t(atlas.pageSize);
  std::vector<std::vector<uint64_t>> pages(size_t(atlas.pageCount));
  for (auto& p : pages) p.assign((side * side + 63) / 64, 0);
  for (const AtlasEntry& e : atlas.entries) {
    const Instance& inst = scene.instances[size_t(e.instance)];
    const Mesh& mesh = scene.meshes[size_t(inst.mesh)];
    const glm::dmat4 model(inst.transform);
    std::vector<uint64_t>& bits = pages[size_t(e.page)];
    const double size = double(atlas.pageSize);
    for (const Primitive& prim : mesh.primitives) {
      for (size_t t = 0; t + 2 < prim.indices.size(); t += 3) {
        const uint32_t idx[3] = {prim.indices[t], prim.indices[t + 1], prim.indices[t + 2]};
        glm::dvec2 uv[3];
        glm::dvec3 world[3];
        for (int k = 0; k < 3; ++k) {
          uv[k] = (glm::dvec2(prim.uv1[idx[k]]) * glm::dvec2(e.scale) + glm::dvec2(e.offset)) * size;
          world[k] = glm::dvec3(model * glm::dvec4(glm::dvec3(prim.positions[idx[k]]), 1.0));
        }
        if (!(glm::length(glm::cross(world[1] - world[0], world[2] - world[0])) > 0.0)) continue;
        const glm::dvec2 e1 = uv[1] - uv[0], e2 = uv[2] - uv[0];
        const double area2 = e1.x * e2.y - e1.y * e2.x;
        if (std::fabs(area2) < 1e-12) continue;
        const int x0 = std::max(e.x, int(std::floor(std::min({uv[0].x, uv[1].x, uv[2].x}))) - 1);
        const int x1 = std::min(e.x + e.width - 1, int(std::floor(std::max({uv[0].x, uv[1].x, uv[2].x}))) + 1);
        const int y0 = std::max(e.y, int(std::floor(std::min({uv[0].y, uv[1].y, uv[2].y}))) - 1);
        const int y1 = std::min(e.y + e.height - 1, int(std::floor(std::max({uv[0].y, uv[1].y, uv[2].y}))) + 1);
        for (int y = y0; y <= y1; ++y)
          for (int x = x0; x <= x1; ++x) {
            const size_t i = size_t(y) * side + size_t(x);
            if (bits[i >> 6] >> (i & 63) & 1u) continue;
            const glm::dvec2 d = glm::dvec2(x + 0.5, y + 0.5) - uv[0];
            const double b1 = (d.x * e2.y - d.y * e2.x) / area2;
            const double b2 = (e1.x * d.y - e1.y * d.x) / area2;
            const double eps = -1e-9;
            const bool inside = 1.0 - b1 - b2 >= eps && b1 >= eps && b2 >= eps;
            if (inside || squareOverlapsTriangle(x, y, uv)) bits[i >> 6] |= uint64_t(1) << (i & 63);
          }
      }
    }
  }
  size_t n = 0;
  for (const auto& p : pages)
    for (uint64_t w : p) n += size_t(__builtin_popcountll(w));
  return n;
}

}  // namespace glim::cook
