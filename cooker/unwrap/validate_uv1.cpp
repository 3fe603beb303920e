#include "cooker/unwrap/validate_uv1.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/glm.hpp>

namespace glim::cook {

namespace {

// Edge a->b of a counter-clockwise triangle owns the pixel centres on it when it is a
// top edge (horizontal, pointing left) or a left edge (pointing down).
bool topLeft(const glm::dvec2& a, const glm::dvec2& b) {
  const glm::dvec2 d = b - a;
  return (d.y == 0.0 && d.x < 0.0) || d.y < 0.0;
}

double edge(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& p) {
  return (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
}

}  // namespace

Uv1Check checkUv1(const Mesh& mesh, int gridSize) {
  Uv1Check c;
  c.present = mesh.hasLightmapUV();
  if (!c.present) return c;
  glm::dvec2 lo(1e300), hi(-1e300);
  size_t triangles = 0;
  for (const Primitive& p : mesh.primitives) {
    triangles += p.triangleCount();
    for (const glm::vec2& u : p.uv1) {
      if (u.x < 0.0f || u.y < 0.0f || u.x > 1.0f || u.y > 1.0f) ++c.outsideUnitSquare;
      lo = glm::min(lo, glm::dvec2(u));
      hi = glm::max(hi, glm::dvec2(u));
    }
  }
  if (gridSize <= 0) gridSize = std::clamp(int(std::ceil(4.0 * std::sqrt(double(triangles)))), 64, 1024);
  c.gridSize = gridSize;
  const glm::dvec2 extent = hi - lo;
  if (!(extent.x > 0.0) || !(extent.y > 0.0)) return c;
  const glm::dvec2 scale = glm::dvec2(gridSize) / extent;
  std::vector<uint8_t> count(size_t(gridSize) * size_t(gridSize), 0);
  for (const Primitive& p : mesh.primitives) {
    for (size_t i = 0; i + 2 < p.indices.size(); i += 3) {
      glm::dvec2 v[3];
      for (int k = 0; k < 3; ++k) v[k] = (glm::dvec2(p.uv1[p.indices[i + size_t(k)]]) - lo) * scale;
      const double area = edge(v[0], v[1], v[2]);
      if (area == 0.0) continue;
      if (area < 0.0) std::swap(v[1], v[2]);  // mirrored shells count like any other
      const glm::dvec2 bmin = glm::min(v[0], glm::min(v[1], v[2])), bmax = glm::max(v[0], glm::max(v[1], v[2]));
      const int x0 = std::max(0, int(std::floor(bmin.x - 0.5))), x1 = std::min(gridSize - 1, int(std::ceil(bmax.x - 0.5)));
      const int y0 = std::max(0, int(std::floor(bmin.y - 0.5))), y1 = std::min(gridSize - 1, int(std::ceil(bmax.y - 0.5)));
      for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
          const glm::dvec2 q(x + 0.5, y + 0.5);
          bool inside = true;
          for (int k = 0; k < 3 && inside; ++k) {
            const glm::dvec2 &a = v[k], &b = v[(k + 1) % 3];
            const double e = edge(a, b, q);
            inside = e > 0.0 || (e == 0.0 && topLeft(a, b));
          }
          if (!inside) continue;
          uint8_t& n = count[size_t(y) * size_t(gridSize) + size_t(x)];
          if (n < 255) ++n;
        }
    }
  }
  for (uint8_t n : count) {
    c.coveredPixels += n > 0 ? 1 : 0;
    c.overlappingPixels += n > 1 ? 1 : 0;
  }
  return c;
}

}  // namespace glim::cook
