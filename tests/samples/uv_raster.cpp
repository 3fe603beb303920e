#include "tests/samples/uv_raster.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace glim::sample::test {
namespace {

int findRoot(std::vector<int>& parent, int i) {
  while (parent[static_cast<size_t>(i)] != i) {
    parent[static_cast<size_t>(i)] = parent[static_cast<size_t>(parent[static_cast<size_t>(i)])];
    i = parent[static_cast<size_t>(i)];
  }
  return i;
}

// Separating-axis test between a triangle and an axis-aligned box (2D).
bool triangleOverlapsBox(const glm::dvec2 t[3], const glm::dvec2& lo, const glm::dvec2& hi) {
  for (int axis = 0; axis < 2; ++axis) {
    const double mn = std::min({t[0][axis], t[1][axis], t[2][axis]});
    const double mx = std::max({t[0][axis], t[1][axis], t[2][axis]});
    if (mx <= lo[axis] || mn >= hi[axis]) return false;
  }
  const glm::dvec2 corners[4] = {lo, {hi.x, lo.y}, hi, {lo.x, hi.y}};
  for (int e = 0; e < 3; ++e) {
    const glm::dvec2 a = t[e], b = t[(e + 1) % 3];
    const glm::dvec2 normal(b.y - a.y, a.x - b.x);
    double triMin = 1e300, triMax = -1e300, boxMin = 1e300, boxMax = -1e300;
    for (int k = 0; k < 3; ++k) {
      const double d = glm::dot(normal, t[k]);
      triMin = std::min(triMin, d), triMax = std::max(triMax, d);
    }
    for (const glm::dvec2& c : corners) {
      const double d = glm::dot(normal, c);
      boxMin = std::min(boxMin, d), boxMax = std::max(boxMax, d);
    }
    if (triMax <= boxMin || boxMax <= triMin) return false;
  }
  return true;
}

}  // namespace

std::vector<int> chartPerTriangle(const std::vector<uint32_t>& indices, size_t vertexCount) {
  std::vector<int> parent(vertexCount);
  std::iota(parent.begin(), parent.end(), 0);
  for (size_t i = 0; i + 2 < indices.size(); i += 3) {
    const int a = findRoot(parent, static_cast<int>(indices[i]));
    for (int k = 1; k < 3; ++k) parent[static_cast<size_t>(findRoot(parent, static_cast<int>(indices[i + static_cast<size_t>(k)])))] = a;
  }
  std::vector<int> charts;
  for (size_t i = 0; i + 2 < indices.size(); i += 3) charts.push_back(findRoot(parent, static_cast<int>(indices[i])));
  return charts;
}

ChartRaster rasterizeCharts(const std::vector<glm::vec2>& uv, const std::vector<uint32_t>& indices,
                            const std::vector<int>& chartOfTriangle, int resolution) {
  ChartRaster raster;
  raster.resolution = resolution;
  raster.owner.assign(static_cast<size_t>(resolution) * static_cast<size_t>(resolution), -1);
  constexpr double kShrink = 1e-4;  // touching a texel's edge exactly is no overlap
  for (size_t tri = 0; tri < chartOfTriangle.size(); ++tri) {
    glm::dvec2 t[3];
    for (int k = 0; k < 3; ++k) t[k] = glm::dvec2(uv[indices[3 * tri + static_cast<size_t>(k)]]) * double(resolution);
    const int x0 = std::max(0, static_cast<int>(std::floor(std::min({t[0].x, t[1].x, t[2].x}))));
    const int x1 = std::min(resolution - 1, static_cast<int>(std::floor(std::max({t[0].x, t[1].x, t[2].x}))));
    const int y0 = std::max(0, static_cast<int>(std::floor(std::min({t[0].y, t[1].y, t[2].y}))));
    const int y1 = std::min(resolution - 1, static_cast<int>(std::floor(std::max({t[0].y, t[1].y, t[2].y}))));
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        if (!triangleOverlapsBox(t, {x + kShrink, y + kShrink}, {x + 1 - kShrink, y + 1 - kShrink})) continue;
        int& owner = raster.owner[static_cast<size_t>(y) * static_cast<size_t>(resolution) + static_cast<size_t>(x)];
        if (owner >= 0 && owner != chartOfTriangle[tri]) {
          raster.conflicts.push_back("texel (" + std::to_string(x) + ", " + std::to_string(y) + "): charts " +
                                     std::to_string(owner) + " and " + std::to_string(chartOfTriangle[tri]));
        }
        owner = chartOfTriangle[tri];
      }
    }
  }
  return raster;
}

std::vector<std::string> touchingCharts(const ChartRaster& raster) {
  std::vector<std::string> out;
  const int n = raster.resolution;
  auto at = [&](int x, int y) { return raster.owner[static_cast<size_t>(y) * static_cast<size_t>(n) + static_cast<size_t>(x)]; };
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const int a = at(x, y);
      if (a < 0) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (nx < 0 || ny < 0 || nx >= n || ny >= n) continue;
          const int b = at(nx, ny);
          if (b >= 0 && b != a) {
            out.push_back("texel (" + std::to_string(x) + ", " + std::to_string(y) + ") next to another chart");
          }
        }
      }
    }
  }
  return out;
}

}  // namespace glim::sample::test
