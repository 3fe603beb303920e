// Lightmap chart layout: places rectangular charts (sized in metres) without
// overlap in the unit square, all scaled by one factor so a mesh has a uniform
// texel density, with a gutter between charts. Used by every lightmapped mesh
// the generator builds (boxes: a chart per face; spheres: a chart per cube face).
#pragma once

#include <vector>

#include <glm/glm.hpp>

namespace glim::sample {

// Gutter between two charts, in texels at the scene's texelsPerMeter. The
// bake needs >= 2 so bilinear filtering and dilation never mix charts; the
// extra texel absorbs the atlas packer rounding a mesh's size to whole texels.
// Each chart also keeps half a gutter from the unit square's border, so two
// meshes packed side by side are a full gutter apart as well.
inline constexpr double kLightmapGutterTexels = 3.0;

inline double lightmapGutterMetres(double texelsPerMeter) {
  return kLightmapGutterTexels / texelsPerMeter;
}

struct ChartSize {
  double width = 0.0;   // metres, along the chart's local s axis
  double height = 0.0;  // metres, along the chart's local t axis
};

// Where one chart landed, in UV units.
struct ChartPlacement {
  glm::dvec2 origin{0.0};  // UV of the chart's local (0, 0) corner region
  double scale = 1.0;      // UV units per metre (the same for every chart of a layout)
  bool rotated = false;    // local s runs along V instead of U (long side kept horizontal)
  double width = 0.0;      // local extents in metres, as given
  double height = 0.0;
};

struct ChartLayout {
  std::vector<ChartPlacement> charts;  // same order as the input
  double sideMetres = 0.0;             // the unit square's side in world metres
};

// Shelf packing over a range of strip widths, keeping the layout whose
// bounding square is smallest. Deterministic: ties keep the first candidate.
ChartLayout layoutCharts(const std::vector<ChartSize>& charts, double gutterMetres);

// Maps a point given in a chart's local metres (s in [0,width], t in [0,height])
// to lightmap UV.
glm::vec2 chartPointToUV(const ChartPlacement& chart, double s, double t);

}  // namespace glim::sample
