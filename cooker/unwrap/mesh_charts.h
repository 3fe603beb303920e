// unwrapMesh (unwrap.h) in its three steps, for callers that lay the same charts
// out at several densities (the lightmap budget's search, cooker/plan) or pack
// the charts of several meshes into one layout (docs/bake.md "Unwrap", "Density
// and probes"):
//   chartMesh    weld, segment and flatten: everything that does not depend on
//                the density;
//   layoutCharts pack the charts at a density (lowered until the layout fits);
//   applyCharts  split the vertices along the seams and write uv1 and the mesh's
//                lightmapGrid from a layout's placements.
// unwrapMesh is chartMesh + layoutCharts + applyCharts.
#pragma once

#include <string>
#include <vector>

#include "cooker/unwrap/mesh_topology.h"
#include "cooker/unwrap/pack_charts.h"
#include "cooker/unwrap/parametrise_chart.h"
#include "cooker/unwrap/unwrap.h"

namespace glim::cook {

struct MeshCharts {
  unwrap::WeldedMesh welded;
  std::vector<int32_t> chartOfTriangle;   // per welded triangle; -1 for zero-area ones
  int32_t pointChart = -1;                // the chart of the zero-area triangles (one texel), or -1
  std::vector<unwrap::ChartUv> flat;      // per chart
  std::vector<unwrap::ChartShape> shapes; // per chart, in surface units (what packCharts takes)
  double surfaceArea = 0.0;               // of the charts, object units²
  UnwrapStats stats;                      // counts and warnings; no layout yet
};

Result<MeshCharts> chartMesh(const Mesh& mesh, const UnwrapOptions& options, const std::string& label);

// The charts packed at options.texelsPerUnit, made again at a lower density while larger
// than options.maxLayoutSize (a warning into `warnings`); an error when nothing fits.
Result<unwrap::ChartLayout> layoutCharts(const MeshCharts& charts, const UnwrapOptions& options, const std::string& label,
                                         std::vector<std::string>& warnings);

// Writes the mesh's uv1 and lightmapGrid from `placements` (one per chart, in chart order)
// placed at `texelsPerUnit` in a width × height layout; `group` >= 0 marks a layout that
// several meshes share (LightmapGrid::group). Returns the stats with the layout's figures.
UnwrapStats applyCharts(Mesh& mesh, const MeshCharts& charts, const std::vector<unwrap::ChartPlacement>& placements,
                        double texelsPerUnit, int width, int height, int group = -1);

}  // namespace glim::cook
