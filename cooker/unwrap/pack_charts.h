// Charts into one texel layout (docs/bake.md "Unwrap"). Each chart is turned to
// its smallest bounding rectangle (an edge of its convex hull along an axis),
// scaled to the density and rasterised conservatively (every texel its
// triangles touch: what cooker/texels will fill). Charts then go, largest
// first, into a strip by the raster packer (cooker/atlas/raster_packer.h): of
// the four quarter turns the one whose top ends lowest, at the lowest place
// (then leftmost) where its texels are more than `padding` texels from every
// texel placed before — into other charts' holes and concavities, so every two
// charts' texels are at least `padding` empty texels apart. Beyond
// kProfileChartLimit charts (a mesh of loose triangles) the charts' rectangles
// are packed instead, by the rectangle skyline (cooker/atlas). Deterministic:
// ties break on position, then on chart order.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace glim::cook::unwrap {

constexpr size_t kProfileChartLimit = 50000;

struct ChartShape {
  std::vector<glm::dvec2> uv;       // in surface units
  std::vector<uint32_t> triangles;  // 3 indices into uv per triangle; none: one texel at uv[0]
};

struct ChartPlacement {
  double angle = 0.0;        // rotation applied before scaling, radians
  glm::dvec2 origin{0.0};    // rotated UV × density that lands on texel position `offset`
  glm::dvec2 offset{0.0};
  int x = 0, y = 0, width = 0, height = 0;  // the chart's texels' bounding rectangle
  size_t texels = 0;         // texels the chart touches
};

struct ChartLayout {
  int width = 0, height = 0;  // texels
  double texelsPerUnit = 0.0; // the density the layout was made at
  std::vector<ChartPlacement> charts;
  double rectOccupancy = 0.0;     // texels inside chart rectangles / width × height
  double texelOccupancy = 0.0;    // texels the charts touch / width × height
  bool profiles = true;           // false: rectangles (more than kProfileChartLimit charts)
};

// `square`: of the strip widths tried (`attempts` of them), keep the layout whose longer side
// is shortest (it will fill a square page alone) instead of the one of least area.
ChartLayout packCharts(const std::vector<ChartShape>& charts, double texelsPerUnit, int padding, bool square = false,
                       int attempts = 3);

// Where UV u of a chart placed as p lands, in texels.
glm::dvec2 placeUv(const ChartPlacement& p, double texelsPerUnit, const glm::dvec2& u);

}  // namespace glim::cook::unwrap
