// Meshes and measurements shared by the unwrap tests: generated shapes, and the
// conservative raster of a mesh's lightmap UVs (every texel whose square a
// triangle touches, as cooker/texels rasterises them).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

#include <glm/glm.hpp>

#include "cooker/import/scene.h"

namespace glim::cook::test {

// A unit cube: 8 shared corners, 12 triangles, counter-clockwise from outside.
inline Mesh cubeMesh(bool splitFaces = false) {
  Mesh m;
  Primitive p;
  const glm::vec3 c[8] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  const int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {2, 3, 7, 6}, {1, 2, 6, 5}, {0, 4, 7, 3}};
  if (!splitFaces) {
    p.positions.assign(c, c + 8);
    for (const auto& f : faces) p.indices.insert(p.indices.end(), {uint32_t(f[0]), uint32_t(f[1]), uint32_t(f[2]),
                                                                   uint32_t(f[0]), uint32_t(f[2]), uint32_t(f[3])});
  } else {
    for (const auto& f : faces) {
      const uint32_t b = uint32_t(p.positions.size());
      for (int k = 0; k < 4; ++k) p.positions.push_back(c[f[k]]);
      p.indices.insert(p.indices.end(), {b, b + 1, b + 2, b, b + 2, b + 3});
    }
  }
  m.primitives.push_back(p);
  return m;
}

// An icosphere of radius r, subdivided `levels` times (20·4^levels triangles).
inline Mesh sphereMesh(int levels, float r = 1.0f) {
  const float t = (1.0f + std::sqrt(5.0f)) / 2.0f;
  std::vector<glm::vec3> v = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                              {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<uint32_t> f = {0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10, 2, 10, 7, 6, 7, 1, 8,
                             3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10, 8, 6, 7, 9, 8, 1};
  for (auto& p : v) p = glm::normalize(p);
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto midpoint = [&](uint32_t a, uint32_t b) {
      auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back(glm::normalize(v[a] + v[b]));
      return mid[key] = uint32_t(v.size() - 1);
    };
    std::vector<uint32_t> g;
    for (size_t i = 0; i < f.size(); i += 3) {
      const uint32_t a = f[i], b = f[i + 1], c = f[i + 2];
      const uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      g.insert(g.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    f = std::move(g);
  }
  Mesh m;
  Primitive p;
  for (auto& q : v) {
    p.positions.push_back(q * r);
    p.normals.push_back(q);
  }
  p.indices = f;
  m.primitives.push_back(p);
  return m;
}

// An n×n grid over [0, size]² in XZ with a height field: `triangles` = 2n².
inline Mesh terrainMesh(int n, float size, float bump) {
  Mesh m;
  Primitive p;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const float x = size * float(i) / float(n), z = size * float(j) / float(n);
      p.positions.push_back({x, bump * std::sin(x * 1.7f) * std::cos(z * 1.3f), z});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const uint32_t a = uint32_t(j * (n + 1) + i), b = a + 1, c = a + uint32_t(n + 1), d = c + 1;
      p.indices.insert(p.indices.end(), {a, c, b, b, c, d});
    }
  m.primitives.push_back(p);
  return m;
}

// Whether the texel square [x, x+1]×[y, y+1] and the triangle overlap (separating axes).
inline bool texelTouches(int x, int y, const glm::dvec2 t[3]) {
  const glm::dvec2 lo = glm::min(t[0], glm::min(t[1], t[2])), hi = glm::max(t[0], glm::max(t[1], t[2]));
  if (hi.x <= x || lo.x >= x + 1 || hi.y <= y || lo.y >= y + 1) return false;
  const double area = (t[1].x - t[0].x) * (t[2].y - t[0].y) - (t[2].x - t[0].x) * (t[1].y - t[0].y);
  for (int k = 0; k < 3; ++k) {
    const glm::dvec2 a = t[k], b = t[(k + 1) % 3];
    // Outward normal of edge a->b.
    glm::dvec2 n(b.y - a.y, a.x - b.x);
    if (area < 0) n = -n;
    double minProj = 1e300;
    for (int c = 0; c < 4; ++c) minProj = std::min(minProj, glm::dot(glm::dvec2(x + (c & 1), y + (c >> 1)) - a, n));
    if (minProj >= 0.0) return false;
  }
  return true;
}

// Per texel of a width×height layout, the chart that touches it (-1 none, -2 two or more).
// uv1 · (width, height) are texel coordinates; chartOfTriangle in mesh triangle order.
inline std::vector<int32_t> chartRaster(const Mesh& mesh, const std::vector<int32_t>& chartOfTriangle, int width, int height,
                                        size_t& collisions) {
  std::vector<int32_t> owner(size_t(width) * size_t(height), -1);
  collisions = 0;
  size_t tri = 0;
  for (const Primitive& p : mesh.primitives)
    for (size_t i = 0; i + 2 < p.indices.size(); i += 3, ++tri) {
      const int32_t c = chartOfTriangle[tri];
      if (c < 0) continue;
      glm::dvec2 t[3];
      for (int k = 0; k < 3; ++k) t[k] = glm::dvec2(p.uv1[p.indices[i + size_t(k)]]) * glm::dvec2(width, height);
      const glm::dvec2 lo = glm::min(t[0], glm::min(t[1], t[2])), hi = glm::max(t[0], glm::max(t[1], t[2]));
      for (int y = std::max(0, int(std::floor(lo.y))); y <= std::min(height - 1, int(std::floor(hi.y))); ++y)
        for (int x = std::max(0, int(std::floor(lo.x))); x <= std::min(width - 1, int(std::floor(hi.x))); ++x) {
          if (!texelTouches(x, y, t)) continue;
          int32_t& o = owner[size_t(y) * size_t(width) + size_t(x)];
          if (o == -1) o = c;
          else if (o != c && o != -2) { o = -2; ++collisions; }
        }
    }
  return owner;
}

}  // namespace glim::cook::test
