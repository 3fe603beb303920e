// Rasterises a mesh's lightmap UV triangles into a square texel grid,
// conservatively (a texel counts as covered when the triangle overlaps any of
// its area), recording which chart covers each texel. Charts are the
// connected components of triangles that share vertices.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace glim::sample::test {

// Chart id per triangle (connected components over shared vertex indices).
std::vector<int> chartPerTriangle(const std::vector<uint32_t>& indices, size_t vertexCount);

struct ChartRaster {
  int resolution = 0;
  std::vector<int> owner;  // resolution^2 chart ids, -1 = empty
  std::vector<std::string> conflicts;  // "texel (x, y): charts a and b"
};

ChartRaster rasterizeCharts(const std::vector<glm::vec2>& uv, const std::vector<uint32_t>& indices,
                            const std::vector<int>& chartOfTriangle, int resolution);

// Texels of different charts that touch (8-neighbourhood): the gutter is under ~2 texels there.
std::vector<std::string> touchingCharts(const ChartRaster& raster);

}  // namespace glim::sample::test
