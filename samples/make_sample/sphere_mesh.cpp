#include "samples/make_sample/sphere_mesh.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <glm/gtc/constants.hpp>

#include "samples/make_sample/chart_layout.h"

namespace glim::sample {
namespace {

// Cube faces with s x t = normal (counter-clockwise seen from outside).
struct CubeFace {
  glm::vec3 normal;
  glm::vec3 s;
  glm::vec3 t;
};

constexpr std::array<CubeFace, 6> kCubeFaces = {{
    {{1, 0, 0}, {0, 0, -1}, {0, 1, 0}},
    {{-1, 0, 0}, {0, 0, 1}, {0, 1, 0}},
    {{0, 1, 0}, {1, 0, 0}, {0, 0, -1}},
    {{0, -1, 0}, {1, 0, 0}, {0, 0, 1}},
    {{0, 0, 1}, {1, 0, 0}, {0, 1, 0}},
    {{0, 0, -1}, {-1, 0, 0}, {0, 1, 0}},
}};

}  // namespace

MeshData buildSphereMesh(float radius, int subdivisions, const LightmapUV& lightmap) {
  const int n = std::max(1, subdivisions);

  // Each face covers a sixth of the sphere: its chart is the square of that area.
  const double chartSide = radius * std::sqrt(4.0 * glm::pi<double>() / 6.0);
  ChartLayout layout;
  if (lightmap.enabled) {
    layout = layoutCharts(std::vector<ChartSize>(6, {chartSide, chartSide}),
                          lightmapGutterMetres(lightmap.texelsPerMeter));
  }

  MeshData mesh;
  for (size_t f = 0; f < kCubeFaces.size(); ++f) {
    const CubeFace& face = kCubeFaces[f];
    const auto base = static_cast<uint32_t>(mesh.positions.size());
    for (int j = 0; j <= n; ++j) {
      for (int i = 0; i <= n; ++i) {
        const float a = static_cast<float>(i) / n, b = static_cast<float>(j) / n;
        // Equal-angle warp: grid lines at equal angles, not equal cube distances.
        const float x = std::tan((a - 0.5f) * glm::half_pi<float>());
        const float y = std::tan((b - 0.5f) * glm::half_pi<float>());
        const glm::vec3 dir = glm::normalize(face.normal + face.s * x + face.t * y);
        mesh.positions.push_back(dir * radius);
        mesh.normals.push_back(dir);
        mesh.uv0.push_back({a, 1.0f - b});
        if (lightmap.enabled) mesh.uv1.push_back(chartPointToUV(layout.charts[f], a * chartSide, b * chartSide));
      }
    }
    const auto row = static_cast<uint32_t>(n + 1);
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const uint32_t v00 = base + static_cast<uint32_t>(j) * row + static_cast<uint32_t>(i);
        const uint32_t v10 = v00 + 1, v01 = v00 + row, v11 = v01 + 1;
        for (uint32_t v : {v00, v10, v11, v00, v11, v01}) mesh.indices.push_back(v);
      }
    }
  }
  return mesh;
}

}  // namespace glim::sample
